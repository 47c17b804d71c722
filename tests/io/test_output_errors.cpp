// A failed write names the operating system's reason.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "hocbf/errors.hpp"
#include "hocbf/io/atomic_output.hpp"

namespace hocbf::io {
namespace {

TEST(OutputErrors, ARenameOntoADirectoryNamesTheReason) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("hocbf-output-errors-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "target.csv" / "inside");
  try {
    write_file_atomically((dir / "target.csv").string(), "a,b\n1,2\n");
    ADD_FAILURE() << "writing over a directory succeeded";
  } catch (const RuntimeFailure& e) {
    EXPECT_NE(std::string(e.what()).find("target.csv: Is a directory"), std::string::npos)
        << e.what();
  }
  // Nothing is left behind beside the target.
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hocbf::io
