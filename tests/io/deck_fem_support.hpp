// Shared by the FE deck tests (tests/io/deck_fem*_test.cpp): the base deck of
// a shell part, and the edits the tests make to it. Not a test file: the
// suite globs only *.cpp.
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "demfem/base/status.hpp"
#include "demfem/io/deck.hpp"
#include "support/deck_text.hpp"

namespace demfem::io {
namespace {

using namespace demfem::test;

// A membrane-free shell deck: a quad and a triangle of part 1.
Lines base() {
  return {
      "*KEYWORD",              // 1
      "*CONTROL_TERMINATION",  // 2
      "1.0",                   // 3
      "*MAT_ELASTIC",          // 4
      "1,1000,1e6,0.3",        // 5
      "*SECTION_SHELL",        // 6
      "1,2,,3",                // 7: SECID 1, ELFORM 2, SHRF blank, NIP 3
      "0.01",                  // 8: T1
      "*PART",                 // 9
      "sheet",                 // 10
      "1,1,1",                 // 11
      "*NODE",                 // 12
      "1,0,0,0",               // 13
      "2,1,0,0",               // 14
      "3,1,1,0",               // 15
      "4,0,1,0",               // 16
      "5,2,0,0",               // 17
      "*ELEMENT_SHELL",        // 18
      "1,1,1,2,3,4",           // 19
      "2,1,2,5,3",             // 20: a triangle (N4 blank)
      "*END",                  // 21
  };
}

// `extra` inserted before *END.
Lines with(Lines extra, Lines lines = base()) {
  lines.insert(lines.end() - 1, extra.begin(), extra.end());
  return lines;
}
Lines replaced(int line, const std::string& text, Lines lines = base()) {
  lines.at(static_cast<size_t>(line - 1)) = text;
  return lines;
}

world::WorldModel parse(const Lines& lines) { return parse_deck(join(lines), "fe.k"); }

// 1-based line of the first line equal to `text`.
int line_of(const Lines& lines, const std::string& text) {
  for (size_t k = 0; k < lines.size(); ++k)
    if (lines[k] == text) return static_cast<int>(k + 1);
  ADD_FAILURE() << "no line '" << text << "'";
  return 0;
}

std::string at(const Lines& lines, const std::string& text, const std::string& keyword) {
  return "bad.k:" + std::to_string(line_of(lines, text)) + ": *" + keyword;
}

Lines rigid_plate() {
  return with({"*MAT_RIGID", "2,7800,2e11,0.3", "*PART_INERTIA", "plate", "2,1,2", "0.5,0.5,1.0,3.0",
               "0.1,0.01,0.0,0.2,0.0,0.3", "1.0,0.0,0.0,0.0,0.0,2.0", "*NODE", "11,0,0,1", "12,1,0,1",
               "13,1,1,1", "14,0,1,1", "*ELEMENT_SHELL", "7,2,11,12,13,14"});
}

}  // namespace
}  // namespace demfem::io
