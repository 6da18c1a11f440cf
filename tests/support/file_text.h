#pragma once
/// The whole content of a file as text (empty when it cannot be read): tests compare outputs.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace forkbench::testing_files {

inline std::string readFileText(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

}  // namespace forkbench::testing_files
