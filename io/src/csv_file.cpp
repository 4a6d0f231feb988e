#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#include "demfem/io/output.hpp"

namespace demfem::io {

CsvFile::CsvFile(const std::string& path, const char* header, Resume resume) : path_(path) {
  std::string kept = header;
  if (resume.on()) {
    // The header and the rows up to the checkpoint's time, as they were.
    std::ifstream in(path, std::ios::binary);
    std::string line;
    if (in && std::getline(in, line) && line + '\n' == header) {
      while (std::getline(in, line)) {
        if (line.empty()) continue;
        char* end = nullptr;
        const double t = std::strtod(line.c_str(), &end);
        if (end == line.c_str() || !resume.keeps(t)) break;  // rows are in time order: the rest came after
        kept += line;
        kept += '\n';
      }
    }
  }
  // Written whole to a temporary file and renamed: a restart killed here
  // leaves the old file.
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f || std::fputs(kept.c_str(), f) < 0 || std::fclose(f) != 0 ||
      std::rename(tmp.c_str(), path.c_str()) != 0)
    throw Error(Status::IoError, path + ": cannot write: " + std::strerror(errno));
  file_ = std::fopen(path.c_str(), "a");
  if (!file_) throw Error(Status::IoError, path + ": cannot write: " + std::strerror(errno));
}

CsvFile::~CsvFile() {
  if (file_) std::fclose(file_);
}

void CsvFile::flush() const {
  if (std::fflush(file_) != 0) throw Error(Status::IoError, path_ + ": write failed");
}

}  // namespace demfem::io
