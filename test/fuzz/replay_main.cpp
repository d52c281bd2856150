// SPDX-License-Identifier: GPL-3.0-or-later
// Runs the fuzz target on files, as libFuzzer does on a corpus, with any
// compiler: fuzz_replay FILE_OR_FOLDER... Exits non-zero when an argument
// cannot be read or holds no file; a bug in the target aborts.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv)
{
  std::vector<std::filesystem::path> files;
  for (int a = 1; a < argc; ++a)
  {
    std::error_code error;
    if (std::filesystem::is_directory(argv[a], error))
    {
      for (const auto& entry : std::filesystem::directory_iterator(argv[a]))
        if (entry.is_regular_file())
          files.push_back(entry.path());
    }
    else if (std::filesystem::is_regular_file(argv[a], error))
      files.push_back(argv[a]);
    else
    {
      std::fprintf(stderr, "fuzz_replay: cannot read '%s'\n", argv[a]);
      return 1;
    }
  }
  if (files.empty())
  {
    std::fprintf(stderr, "fuzz_replay: no input file\n");
    return 1;
  }
  for (const std::filesystem::path& path : files)
  {
    std::ifstream in(path, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::printf("%s (%zu bytes)\n", path.c_str(), bytes.size());
    std::fflush(stdout);
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("fuzz_replay: %zu inputs, no failure\n", files.size());
  return 0;
}
