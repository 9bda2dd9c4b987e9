// A file on a web server read by HTTP range requests (libcurl), so that a results file at a
// URL is opened like one on disk: the header first, then only the frames asked for.
//
// How to use:
//   if (isUrl(name)) {
//       auto http = HttpFile::open("https://host/runs/a.svr");   // one request: size, validators
//       http->readAt(offset, dst, n);       // from a cached block, or one ranged GET
//       http->bytesFetched();               // what came over the network so far
//   }
//
// Blocks of kBlockBytes around what is asked for are fetched and kept (a few), so a header
// read field by field costs one request, and a frame one or two. A server that ignores Range
// (200 where 206 was asked) is found at the first response: a file up to kMaxWholeBytes is
// then downloaded whole (said on stderr), a larger one refused with one line. The file's
// ETag / Last-Modified are checked on every response: a file that changes under the reader
// is an error, not a mix of two files. Errors are HttpError, one line naming the URL
// ("https://host/a.svr: HTTP 404 Not Found"); `badInput` tells a wrong URL (4xx, not a
// results file's server) from a failure of the network or server.
#pragma once

#include <cstdint>
#include <list>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace stripview {

struct HttpError : std::runtime_error {
    HttpError(const std::string& what, bool badInput) : std::runtime_error(what), badInput(badInput) {}
    bool badInput;  // the URL names nothing readable (4xx, no range support past the limit)
};

// True for a name that is an http:// or https:// URL (inline: builds without libcurl refuse
// URLs by it).
inline bool isUrl(const std::string& name) {
    return name.rfind("http://", 0) == 0 || name.rfind("https://", 0) == 0;
}

class HttpFile {
public:
    static constexpr uint64_t kBlockBytes = uint64_t(1) << 18;     // 256 KiB per ranged GET, at least
    static constexpr size_t kCachedBlocks = 8;                      // 2 MiB kept
    static constexpr uint64_t kMaxWholeBytes = uint64_t(256) << 20;  // a server without Range: at most this whole

    // Asks for the first block; throws HttpError.
    static std::shared_ptr<HttpFile> open(const std::string& url);
    ~HttpFile();
    HttpFile(const HttpFile&) = delete;
    HttpFile& operator=(const HttpFile&) = delete;

    uint64_t size() const { return size_; }
    // Reads n bytes at offset; fewer only past the end. Throws HttpError.
    size_t readAt(uint64_t offset, void* dst, size_t n);
    uint64_t bytesFetched() const { return fetched_; }
    size_t requests() const { return requests_; }
    bool rangesSupported() const { return ranges_; }
    const std::string& url() const { return url_; }

private:
    struct Block {
        uint64_t offset = 0;
        std::vector<unsigned char> bytes;
    };
    struct Response;
    explicit HttpFile(std::string url);
    Response get(uint64_t first, uint64_t last);  // bytes first..last (inclusive)
    const Block& blockAt(uint64_t offset, uint64_t wanted);
    std::string url_;
    void* curl_ = nullptr;  // CURL*, reused: one connection kept alive
    uint64_t size_ = 0, fetched_ = 0;
    size_t requests_ = 0;
    bool ranges_ = true;
    std::string etag_, lastModified_;
    std::list<Block> blocks_;  // most recent first
};

}  // namespace stripview
