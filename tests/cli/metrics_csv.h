// Test helper: one column of a metrics.csv text (header row, then one row per episode), for
// the CLI and run tests that compare learning curves.
#pragma once

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace pitch::testing {

/// The values of column `name` of the CSV text `csv` (a failed expectation when it is absent).
inline std::vector<double> csv_column(const std::string& csv, const std::string& name) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  int index = -1, i = 0;
  std::istringstream header(line);
  for (std::string cell; std::getline(header, cell, ','); ++i)
    if (cell == name) index = i;
  EXPECT_GE(index, 0) << "no column " << name;
  std::vector<double> out;
  if (index < 0) return out;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string cell;
    for (int c = 0; c <= index; ++c) std::getline(row, cell, ',');
    out.push_back(std::stod(cell));
  }
  return out;
}

}  // namespace pitch::testing
