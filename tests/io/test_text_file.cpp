#include "io/text_file.hpp"

#include "io/io_test_support.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

TEST(WriteTextFileAtomically, WritesReplacesAndLeavesNoTemporary) {
  periship::io::test::ScratchDir dir;
  const auto path = dir / "summary.json";
  periship::io::write_text_file_atomically(path, "first\n");
  EXPECT_EQ(periship::io::test::read_text(path), "first\n");
  periship::io::write_text_file_atomically(path, "second");
  EXPECT_EQ(periship::io::test::read_text(path), "second");
  EXPECT_EQ(periship::io::read_text_file(path), "second");
  EXPECT_FALSE(std::filesystem::exists(dir / "summary.json.tmp"));
}

TEST(WriteTextFileAtomically, FailureNamesThePath) {
  periship::io::test::ScratchDir dir;
  const auto path = dir / "no_such_folder" / "summary.json";
  try {
    periship::io::write_text_file_atomically(path, "x");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

TEST(ReadTextFile, AMissingFileIsEmpty) {
  periship::io::test::ScratchDir dir;
  EXPECT_EQ(periship::io::read_text_file(dir / "absent"), "");
}
