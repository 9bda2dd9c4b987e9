// Small file helpers of the tests: a file's bytes, whether anything is at a path, and an
// edit of a text that must find what it replaces.
#pragma once

#include <sys/stat.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace stripview::test {

inline std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// Anything at `path`, a dangling link too: what "no file left behind" checks need.
inline bool exists(const std::string& path) {
    struct stat st {};
    return ::lstat(path.c_str(), &st) == 0;
}

// `s` with the first `from` replaced by `to`; a `from` not in `s` is a mistake in the test.
inline std::string replaced(std::string s, const std::string& from, const std::string& to) {
    const size_t at = s.find(from);
    if (at == std::string::npos) throw std::logic_error("no " + from);
    return s.replace(at, from.size(), to);
}

}  // namespace stripview::test
