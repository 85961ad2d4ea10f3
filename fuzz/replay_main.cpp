// A fuzz harness as a test: its seeds and its past findings, each run once (fuzz/CMakeLists.txt).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) __attribute__((weak));

namespace {

namespace fs = std::filesystem;

TEST(FuzzReplay, SeedsAndPastFindingsRunClean) {
  const char* src = std::getenv("COG_SOURCE_DIR");
  ASSERT_NE(src, nullptr) << "run through ctest (COG_SOURCE_DIR)";
  if (LLVMFuzzerInitialize) LLVMFuzzerInitialize(nullptr, nullptr);
  int inputs = 0;
  for (const char* kind : {"corpus", "regressions"}) {
    const fs::path dir = fs::path(src) / "fuzz" / kind / COG_FUZZ_TARGET;
    if (!fs::is_directory(dir)) continue;
    for (const auto& f : fs::directory_iterator(dir)) {
      std::ifstream in(f.path(), std::ios::binary);
      const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      SCOPED_TRACE(f.path().string());
      // A harness aborts on anything but acceptance or a one-line refusal (fuzz/fuzz.hpp).
      LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
      ++inputs;
    }
  }
  EXPECT_GT(inputs, 0) << "no seeds for " << COG_FUZZ_TARGET;
}

}  // namespace
