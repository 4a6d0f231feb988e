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

#include <cstddef>
#include <type_traits>
#include <vector>

namespace demfem {

// A vector of records listed one member at a time (so the state layout names
// each member and its type): the member's values gathered into a column, the
// column listed, and the values put back — after a read, into as many
// records as the column holds. A member that is an array T[N] makes a
// column of N values per record.
template <class A, class R, class M>
void archive_member(A& a, const std::string& name, std::vector<R>& records, M R::*member) {
  if constexpr (std::is_array_v<M>) {
    using T = std::remove_extent_t<M>;
    constexpr size_t n = std::extent_v<M>;
    std::vector<T> column(n * records.size());
    for (size_t k = 0; k < records.size(); ++k)
      for (size_t j = 0; j < n; ++j) column[n * k + j] = (records[k].*member)[j];
    a(name.c_str(), column);
    records.resize(column.size() / n);
    for (size_t k = 0; k < records.size(); ++k)
      for (size_t j = 0; j < n; ++j) (records[k].*member)[j] = column[n * k + j];
  } else {
    std::vector<M> column(records.size());
    for (size_t k = 0; k < records.size(); ++k) column[k] = records[k].*member;
    a(name.c_str(), column);
    records.resize(column.size());
    for (size_t k = 0; k < records.size(); ++k) records[k].*member = column[k];
  }
}

}  // namespace demfem
