#pragma once
// The state a checkpoint holds, listed once beside each class that holds it
// (MuJoCo's split: the model is fixed during a run, the data changes; only
// the data is listed). A class with run state has
//
//   template <class A> void archive(A& a);
//
// which calls a(name, field) for every field that changes during a run. The
// same list writes and reads a checkpoint (io/checkpoint.cpp), so the two
// cannot drift apart, and its names and types make the checkpoint's state
// layout, which a reader compares with its own before it reads a value. A
// field is a double, an integer, a bool, a Vec3, or a std::vector of those;
// a name is a path ("particles/x").
#include <string>
#include <utility>

namespace demfem {

// An archive that puts `prefix` in front of every name (a part's list
// inside its owner's: "dem/" + "particles/x").
template <class A>
struct PrefixedArchive {
  A& inner;
  std::string prefix;
  template <class T>
  void operator()(const char* name, T& field) {
    inner((prefix + name).c_str(), field);
  }
};

template <class A>
PrefixedArchive<A> prefixed(A& a, std::string prefix) {
  return {a, std::move(prefix)};
}

}  // namespace demfem
