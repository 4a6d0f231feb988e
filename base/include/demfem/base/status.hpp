#pragma once
// Status codes of the engine, with their messages, generated from one list
// (the C API exposes the same list).
#include <string>

namespace demfem {

// Each entry: the C++ name, the C name (DEMFEM_STATUS_<C name> in the C
// header, capi/include/demfem/demfem.h, checked against this list at compile
// time), the code, the message.
#define DEMFEM_STATUS_LIST(X)                                                                           \
  X(Ok, OK, 0, "success")                                                                               \
  X(InvalidInput, INVALID_INPUT, 1, "invalid input")                                                    \
  X(NonFiniteState, NON_FINITE_STATE, 2, "non-finite state (the run has blown up)")                     \
  X(TooSmallPeriodicBox, TOO_SMALL_PERIODIC_BOX, 3, "periodic box too small for the interaction range") \
  X(IoError, IO_ERROR, 4, "input/output error")                                                         \
  X(Locked, LOCKED, 5, "the world is locked during a step")                                             \
  X(OutOfMemory, OUT_OF_MEMORY, 6, "out of memory")                                                     \
  X(InvertedElement, INVERTED_ELEMENT, 7, "an element collapsed or turned inside out")                  \
  X(InvalidArgument, INVALID_ARGUMENT, 8, "invalid argument (NULL, wrong count or size, not finite)")   \
  X(WrongPhase, WRONG_PHASE, 9, "call not allowed in this phase of the world (building or running)")    \
  X(StaleId, STALE_ID, 10, "the id is stale, of another kind or of another world")                      \
  X(CallbackFailed, CALLBACK_FAILED, 11, "a host callback returned a failure status")                   \
  X(VersionMismatch, VERSION_MISMATCH, 12, "the header and the library have different ABI versions")    \
  X(InternalError, INTERNAL_ERROR, 13, "internal error")

enum class Status : int {
#define DEMFEM_STATUS_ENUM(name, c_name, code, msg) name = code,
  DEMFEM_STATUS_LIST(DEMFEM_STATUS_ENUM)
#undef DEMFEM_STATUS_ENUM
};

const char* status_message(Status s);

// An error raised while setting a model up (never on the per-step hot path).
class Error : public std::exception {
 public:
  Error(Status s, std::string what) : status_(s), what_(std::move(what)) {}
  const char* what() const noexcept override { return what_.c_str(); }
  Status status() const noexcept { return status_; }

 private:
  Status status_;
  std::string what_;
};

}  // namespace demfem
