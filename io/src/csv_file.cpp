#include <cerrno>
#include <cstring>

#include "demfem/io/output.hpp"

namespace demfem::io {

CsvFile::CsvFile(const std::string& path, const char* header) : path_(path) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw Error(Status::IoError, path + ": cannot write: " + std::strerror(errno));
  std::fputs(header, file_);
}

CsvFile::~CsvFile() {
  if (file_) std::fclose(file_);
}

void CsvFile::flush() const {
  if (std::fflush(file_) != 0) throw Error(Status::IoError, path_ + ": write failed");
}

}  // namespace demfem::io
