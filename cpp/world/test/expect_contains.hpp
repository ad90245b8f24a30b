#pragma once

#include <gtest/gtest.h>

#include <string>

// gtest without gmock: passes when `text` contains `part`, and prints both when not.
inline ::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

#define EXPECT_CONTAINS(text, part) EXPECT_TRUE(contains((text), (part)))
