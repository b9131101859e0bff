// Every file of every fuzz corpus (tests/fuzz/corpus/<body>/) through its
// body: the seeds, and each input that once crashed, hung or broke a
// property. Run under -DRALIGN_SANITIZE=address,undefined, these are the
// sanitizer findings' regression tests too.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fuzz_bodies.hpp"

namespace {

namespace fs = std::filesystem;

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream s(list);
  for (std::string item; std::getline(s, item, ',');) out.push_back(item);
  return out;
}

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class CorpusReplay : public ::testing::TestWithParam<std::string> {};

TEST_P(CorpusReplay, EveryFilePassesItsBody) {
  const fs::path dir = fs::path(RALIGN_FUZZ_CORPUS) / GetParam();
  ASSERT_TRUE(fs::is_directory(dir)) << dir << " is missing";
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file() || entry.path().filename() == "README.md") continue;
    ++files;
    EXPECT_NO_THROW(ralign::fuzz::run_body(GetParam(), read_bytes(entry.path()))) << entry.path();
  }
  EXPECT_GT(files, 0) << "no seed in " << dir;
}

INSTANTIATE_TEST_SUITE_P(Corpus, CorpusReplay, ::testing::ValuesIn(split(RALIGN_FUZZ_BODIES)),
                         [](const auto& info) { return info.param; });

}  // namespace
