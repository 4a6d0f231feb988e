#include "demfem/base/status.hpp"

namespace demfem {

const char* status_message(Status s) {
  switch (s) {
#define DEMFEM_STATUS_CASE(name, c_name, code, msg) \
  case Status::name:                                \
    return msg;
    DEMFEM_STATUS_LIST(DEMFEM_STATUS_CASE)
#undef DEMFEM_STATUS_CASE
  }
  return "unknown status";
}

}  // namespace demfem
