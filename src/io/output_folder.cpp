#include "io/output_folder.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "io/text.hpp"

namespace stripview {

namespace {

constexpr const char kFramesTag[] = "_frames.";
constexpr size_t kSuffixDigits = 12;

std::string safeStem(const std::string& stem) {
    std::string s = stem.substr(0, 160);  // the folder's and the members' names within NAME_MAX
    for (char& c : s) {
        const unsigned char u = static_cast<unsigned char>(c);
        if (!std::isalnum(u) && c != '.' && c != '-' && c != '+' && c != '_') c = '_';
    }
    if (s.empty() || s[0] == '.') s.insert(0, "_");  // never a hidden or a "." / ".." name
    return s;
}

bool isOurFolderName(const std::string& name) {
    const size_t tag = name.rfind(kFramesTag);
    if (tag == std::string::npos || tag == 0) return false;
    const std::string hex = name.substr(tag + sizeof kFramesTag - 1);
    if (hex.size() != kSuffixDigits) return false;
    for (char c : hex)
        if (!std::isxdigit(static_cast<unsigned char>(c))) return false;
    return name.find('/') == std::string::npos && name[0] != '.';
}

// The .vtp and .vtm files of one of our folders and then the folder (left where anything else is in
// it). std::filesystem, not lstat/readdir: a 32-bit build without large-file stat gets
// EOVERFLOW for a 64-bit inode (armhf).
void removeOurFolder(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::is_directory(fs::symlink_status(path, ec))) return;
    std::vector<fs::path> members;
    for (fs::directory_iterator it(path, ec), end; !ec && it != end; it.increment(ec))
        if ((it->path().extension() == ".vtp" || it->path().extension() == ".vtm") && fs::is_regular_file(it->symlink_status(ec))) members.push_back(it->path());
    for (const fs::path& m : members) fs::remove(m, ec);
    ::rmdir(path.c_str());
}

// The first 64 KiB of a file (the displaced index: its first entry is all we need).
std::string headOf(const std::string& path) {
    std::string head(1 << 16, '\0');
    const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return "";
    const ssize_t n = ::read(fd, head.data(), head.size());
    ::close(fd);
    head.resize(n > 0 ? size_t(n) : 0);
    return head;
}

}  // namespace

std::string safeOutputStem(const std::string& stem) { return safeStem(stem); }

std::string collectionFolderOf(const std::string& indexText) {
    const size_t at = indexText.find("file=\"");
    if (at == std::string::npos) return "";
    const size_t begin = at + 6, slash = indexText.find('/', begin), quote = indexText.find('"', begin);
    if (slash == std::string::npos || quote == std::string::npos || slash > quote) return "";
    const std::string folder = indexText.substr(begin, slash - begin);
    return isOurFolderName(folder) ? folder : "";
}

OutputFolder OutputFolder::create(const std::string& indexPath, const std::string& stem) {
    OutputFolder f;
    f.indexDir_ = std::filesystem::path(indexPath).parent_path().string();
    if (f.indexDir_.empty()) f.indexDir_ = ".";
    f.stem_ = safeStem(stem);
    for (int attempt = 0; attempt < 100; ++attempt) {
        const std::string name = f.stem_ + kFramesTag + randomNameSuffix();
        const std::string path = f.indexDir_ + "/" + name;
        const InterruptsHeld held;  // created and registered as one step for Ctrl-C
        if (::mkdir(path.c_str(), 0755) == 0) {
            f.registered_.emplace_back(path);
            f.name_ = name;
            f.path_ = path;
            return f;
        }
        if (errno != EEXIST) {
            const int e = errno;
            throw OutputError(printable(indexPath) + ": cannot create a folder in " + printable(f.indexDir_) + ": " +
                              std::strerror(e));
        }
    }
    throw OutputError(printable(indexPath) + ": cannot create a unique folder in " + printable(f.indexDir_));
}

OutputFolder::OutputFolder(OutputFolder&& o) noexcept
    : indexDir_(std::move(o.indexDir_)), stem_(std::move(o.stem_)), name_(std::move(o.name_)),
      path_(std::move(o.path_)), files_(std::move(o.files_)), registered_(std::move(o.registered_)),
      published_(o.published_) {
    o.published_ = true;
}

OutputFolder::~OutputFolder() {
    if (!published_) discard();
}

std::string OutputFolder::add(const std::string& name) {
    std::string path = path_ + "/" + name;
    registered_.emplace_back(path);  // before it exists: a Ctrl-C between its rename and here
    files_.push_back(path);
    return path;
}

void OutputFolder::discard() noexcept {
    for (const std::string& f : files_) ::unlink(f.c_str());
    if (!path_.empty()) ::rmdir(path_.c_str());
    registered_.clear();
}

void OutputFolder::publishWith(OutputFile& index) {
    // Held to the end: the new collection whole in place and the old one gone, or neither.
    const InterruptsHeld held;
    const std::string previous = index.commitExchanging();
    published_ = true;
    registered_.clear();
    if (previous.empty()) return;
    const std::string folder = collectionFolderOf(headOf(previous));
    if (!folder.empty() && folder != name_) removeOurFolder(indexDir_ + "/" + folder);
    ::unlink(previous.c_str());
}

}  // namespace stripview
