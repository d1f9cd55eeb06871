// Runs a fuzz target over files given on the command line (or every file of given folders),
// for builds without libFuzzer: the fuzz smoke test of ctest replays the seed corpus this way.
#include <dirent.h>
#include <sys/stat.h>

#include <cstdint>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {
int runFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), {});
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  return 1;
}
}  // namespace

int main(int argc, char** argv) {
  int inputs = 0;
  for (int a = 1; a < argc; ++a) {
    struct stat info;
    if (::stat(argv[a], &info) != 0) {
      std::cerr << argv[a] << ": no such file or folder\n";
      return 2;
    }
    if (S_ISDIR(info.st_mode)) {
      DIR* folder = ::opendir(argv[a]);
      std::vector<std::string> names;
      for (dirent* entry; (entry = ::readdir(folder));) {
        if (entry->d_name[0] != '.') names.push_back(std::string(argv[a]) + "/" + entry->d_name);
      }
      ::closedir(folder);
      for (const std::string& name : names) inputs += runFile(name);
    } else {
      inputs += runFile(argv[a]);
    }
  }
  std::cout << "ran " << inputs << " inputs\n";
  return inputs > 0 ? 0 : 1;
}
