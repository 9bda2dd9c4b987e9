// A collection of files published as one: member files (a .pvd's frames) in a fresh folder of
// their own, and an index (the .pvd) that names them, written last.
//
// How to use:
//   OutputFolder frames = OutputFolder::create("out/run.pvd", "run");  // out/run_frames.<hex>/
//   exportMesh(frames.add("run_0.vtp"), ...);   // Ctrl-C from here removes it and the folder
//   OutputFile index = OutputFile::create("out/run.pvd");
//   index.write(...);                           // names "run_frames.<hex>/run_0.vtp", ...
//   frames.publishWith(index);                  // the index exchanged into place, the folder
//                                               // kept, and the collection it displaced removed
//   // an exception before publishWith: the destructor removes the files and the folder
//
// Two runs writing one index each have their own folder; each publishes by exchanging its
// index with the one in place (OutputFile::commitExchanging), so each displaces exactly one
// previous collection and removes it: the index always names a whole folder of one run.
// Only a folder of this naming ("<stem>_frames.<12 hex digits>", beside the index) is ever
// removed, and only the regular files in it: an index of other making loses nothing it names.
#pragma once

#include <string>
#include <vector>

#include "io/interrupt.hpp"
#include "io/output_file.hpp"

namespace stripview {

class OutputFolder {
public:
    // A new folder "<dir of index>/<safe stem>_frames.<12 hex>" (mkdir(2): never an existing
    // one). `stem` is made safe for every reader: bytes other than letters, digits, '.', '-',
    // '+' and '_' become '_' (a backslash, tab or newline in a name would not survive a .pvd
    // reader). Throws OutputError naming the index.
    static OutputFolder create(const std::string& indexPath, const std::string& stem);
    OutputFolder(OutputFolder&& o) noexcept;
    OutputFolder& operator=(OutputFolder&&) = delete;
    OutputFolder(const OutputFolder&) = delete;
    OutputFolder& operator=(const OutputFolder&) = delete;
    ~OutputFolder();  // not published: removes the added files and the folder

    // The path for a member file `name` (registered for Ctrl-C before it exists).
    std::string add(const std::string& name);
    // "<folder name>/<name>": how the index names a member, relative to itself.
    std::string relative(const std::string& name) const { return name_ + "/" + name; }
    // The safe stem, for the members' names.
    const std::string& stem() const { return stem_; }
    const std::string& path() const { return path_; }

    // Commits the index by exchange, keeps the folder, and removes the collection the index
    // displaced (its folder, where it is one of ours, and the old index). Throws OutputError.
    void publishWith(OutputFile& index);

private:
    OutputFolder() = default;
    void discard() noexcept;
    std::string indexDir_, stem_, name_, path_;
    std::vector<std::string> files_;
    std::vector<RegisteredTemporary> registered_;  // the folder, then each file
    bool published_ = false;
};

// `stem` made safe as create() makes it (its folder's name and its members' start with it).
std::string safeOutputStem(const std::string& stem);

// The folder a displaced index named, where it is one of OutputFolder's beside it (the text
// up to the first '/' of its first file="..." attribute); "" otherwise. For tests and cleanup.
std::string collectionFolderOf(const std::string& indexText);

}  // namespace stripview
