#include "base/atomic_file.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "base/error.h"
#include "support/expect_error.h"
#include "support/scratch_dir.h"
#include "test_paths.h"

namespace quatcam::base {
namespace {

using quatcam::test::expect_precondition_error;

namespace fs = std::filesystem;

std::string file_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<fs::path> folder_entries(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& entry : fs::directory_iterator(dir)) out.push_back(entry.path().filename());
  return out;
}

// Runs f, expects quatcam::Error (not InputError: a disk failure is not bad input) whose
// message has every part.
template <typename F>
void expect_error(F&& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    ADD_FAILURE() << "a disk failure is not bad input: " << e.what();
  } catch (const Error& e) {
    const std::string what = e.what();
    for (const std::string& part : parts)
      EXPECT_NE(what.find(part), std::string::npos) << "'" << what << "' lacks '" << part << "'";
  }
}

TEST(AtomicFile, WritesTheBytesExactly) {
  const fs::path dir = image::scratch_dir();
  // NUL, CR, a byte above 0x7f, and more than one stdio buffer.
  static constexpr char kHead[] = "line 1\nline 2\r\n\0binary\xff";
  const std::string bytes = std::string(kHead, sizeof kHead - 1) + std::string(70000, 'x');
  write_file_atomic(dir / "poses.json", bytes);
  EXPECT_EQ(file_text(dir / "poses.json"), bytes);
  EXPECT_EQ(folder_entries(dir), std::vector<fs::path>{"poses.json"});  // no temporary left
}

TEST(AtomicFile, EmptyBytesGiveAnEmptyFile) {
  const fs::path dir = image::scratch_dir();
  write_file_atomic(dir / "empty.txt", "");
  EXPECT_TRUE(fs::is_regular_file(dir / "empty.txt"));
  EXPECT_EQ(fs::file_size(dir / "empty.txt"), 0u);
}

TEST(AtomicFile, ReplacesAnExistingFileWhole) {
  const fs::path dir = image::scratch_dir();
  write_file_atomic(dir / "images.txt", std::string(100000, 'o'));  // longer than the new text
  write_file_atomic(dir / "images.txt", "new\n");
  EXPECT_EQ(file_text(dir / "images.txt"), "new\n");
  EXPECT_EQ(folder_entries(dir), std::vector<fs::path>{"images.txt"});
}

TEST(AtomicFile, MissingFolderThrowsErrorNamingThePathAndLeavesNothing) {
  const fs::path dir = image::scratch_dir();
  const fs::path target = dir / "no_such_folder" / "poses.json";
  expect_error([&] { write_file_atomic(target, "{}"); },
               {target.string(), "No such file or directory"});
  EXPECT_FALSE(fs::exists(target.parent_path()));
  EXPECT_TRUE(folder_entries(dir).empty());
}

TEST(AtomicFile, WriteOntoADirectoryThrowsErrorAndRemovesTheTemporaryFile) {
  // Tests run as root, so permissions cannot force a failure; renaming a file onto a directory
  // fails for root too, after the temporary file has been written in full.
  const fs::path dir = image::scratch_dir();
  const fs::path target = dir / "taken";
  fs::create_directory(target);
  expect_error([&] { write_file_atomic(target, "data"); }, {target.string(), "Is a directory"});
  EXPECT_EQ(folder_entries(dir), std::vector<fs::path>{"taken"});
  EXPECT_TRUE(fs::is_directory(target));
  EXPECT_TRUE(fs::is_empty(target));
}

TEST(AtomicFile, PathWithoutFileNameIsAnError) {
  const fs::path dir = image::scratch_dir();
  const fs::path target = dir / "";  // ".../" names a folder, not a file
  expect_error([&] { write_file_atomic(target, "data"); }, {target.string(), "not a file name"});
  EXPECT_TRUE(folder_entries(dir).empty());
}

TEST(AtomicFile, TemporaryFileSitsHiddenBesideTheTarget) {
  const fs::path dir = image::scratch_dir();
  const fs::path target = dir / "transforms.json";
  AtomicFile out(target);
  ASSERT_NE(out.file(), nullptr);
  EXPECT_EQ(out.target(), target);
  // Same folder, so rename(2) replaces the target in one step on one file system.
  EXPECT_EQ(out.temp_path().parent_path(), dir);
  EXPECT_EQ(out.temp_path().filename().string().rfind(".transforms.json.tmp-", 0), 0u)
      << out.temp_path();
  EXPECT_TRUE(fs::exists(out.temp_path()));
  EXPECT_FALSE(fs::exists(target));  // nothing at the target until commit()
  ASSERT_GE(std::fputs("{}\n", out.file()), 0);
  out.commit();
  EXPECT_EQ(out.file(), nullptr);
  EXPECT_EQ(file_text(target), "{}\n");
  EXPECT_EQ(folder_entries(dir), std::vector<fs::path>{"transforms.json"});
}

TEST(AtomicFile, DestroyedWithoutCommitLeavesTheTargetAsItWas) {
  const fs::path dir = image::scratch_dir();
  const fs::path target = dir / "cameras.txt";
  write_file_atomic(target, "old\n");
  {
    AtomicFile out(target);
    std::fputs("half-written", out.file());
    // an exception on the way: no commit()
  }
  EXPECT_EQ(file_text(target), "old\n");
  EXPECT_EQ(folder_entries(dir), std::vector<fs::path>{"cameras.txt"});
}

TEST(AtomicFile, SecondCommitIsAPreconditionError) {
  const fs::path dir = image::scratch_dir();
  AtomicFile out(dir / "a.txt");
  out.commit();
  expect_precondition_error([&] { (void)out.commit(); }, "AtomicFile::commit",
                            "a.txt' was already committed");
  EXPECT_EQ(folder_entries(dir), std::vector<fs::path>{"a.txt"});
}

TEST(PrepareOutputFolder, AFileInTheWayIsNamedWithTheFoldersRole) {
  const fs::path dir = image::scratch_dir();
  const fs::path file = dir / "afile";
  write_file_atomic(file, "a file");
  // Issue 18: `--video afile/x.mp4` blamed "the output folder"; the message names the role.
  quatcam::test::expect_input_error([&] { (void)prepare_output_folder(file.string(), "--video's folder"); }, {},
                                    fmt::format("cannot write to --video's folder '{}': it is a file, not a folder",
                                                file.string()));
  // A file among the parents is named itself, not only the folder that could not be made.
  const fs::path below = file / "sub" / "deeper";
  quatcam::test::expect_input_error([&] { (void)prepare_output_folder(below.string(), "--video's folder"); }, {},
                                    fmt::format("cannot create --video's folder '{}': '{}' is a file, not a folder",
                                                below.string(), file.string()));
  quatcam::test::expect_input_error([&] { (void)prepare_output_folder(""); }, {}, "output folder is empty");
  EXPECT_EQ(file_text(file), "a file");
  EXPECT_EQ(prepare_output_folder((dir / "made" / "here").string()), dir / "made" / "here");
  EXPECT_TRUE(fs::is_directory(dir / "made" / "here"));
}

}  // namespace
}  // namespace quatcam::base
