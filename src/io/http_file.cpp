#include "io/http_file.hpp"

#include <curl/curl.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <iostream>

#include "io/text.hpp"

namespace stripview {

namespace {

// What a response's callbacks collect.
struct Collected {
    std::vector<unsigned char> body;
    uint64_t limit = 0;  // more body than this aborts the transfer (a server that ignores Range)
    bool overLimit = false;
    std::string contentRange, etag, lastModified;
};

size_t onBody(char* data, size_t size, size_t count, void* user) {
    auto* c = static_cast<Collected*>(user);
    const size_t n = size * count;
    if (c->body.size() + n > c->limit) {
        c->overLimit = true;
        return 0;  // CURLE_WRITE_ERROR: stop reading
    }
    c->body.insert(c->body.end(), data, data + n);
    return n;
}

std::string lower(std::string s) {
    for (char& ch : s) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    return s;
}

size_t onHeader(char* data, size_t size, size_t count, void* user) {
    auto* c = static_cast<Collected*>(user);
    const size_t n = size * count;
    const std::string line(data, n);
    if (line.rfind("HTTP/", 0) == 0) {  // a new response (after a redirect): its headers only
        c->contentRange.clear(), c->etag.clear(), c->lastModified.clear();
        return n;
    }
    const size_t colon = line.find(':');
    if (colon == std::string::npos) return n;
    const std::string key = lower(line.substr(0, colon));
    std::string value = line.substr(colon + 1);
    while (!value.empty() && std::isspace(static_cast<unsigned char>(value.front()))) value.erase(0, 1);
    while (!value.empty() && std::isspace(static_cast<unsigned char>(value.back()))) value.pop_back();
    if (key == "content-range") c->contentRange = value;
    if (key == "etag") c->etag = value;
    if (key == "last-modified") c->lastModified = value;
    return n;
}

// The total of "bytes 0-262143/1048576"; 0 where it says none.
uint64_t totalOf(const std::string& contentRange) {
    const size_t slash = contentRange.rfind('/');
    if (slash == std::string::npos || contentRange.compare(slash + 1, 1, "*") == 0) return 0;
    return std::strtoull(contentRange.c_str() + slash + 1, nullptr, 10);
}

struct GlobalInit {
    GlobalInit() { curl_global_init(CURL_GLOBAL_DEFAULT); }
};

}  // namespace

struct HttpFile::Response {
    long status = 0;
    Collected got;
};

HttpFile::HttpFile(std::string url) : url_(std::move(url)) {
    static GlobalInit init;  // once, before the first handle (libcurl is not yet thread-safe there)
    curl_ = curl_easy_init();
    if (!curl_) throw HttpError(printable(url_) + ": cannot start libcurl", false);
}

HttpFile::~HttpFile() {
    if (curl_) curl_easy_cleanup(static_cast<CURL*>(curl_));
}

HttpFile::Response HttpFile::get(uint64_t first, uint64_t last) {
    CURL* c = static_cast<CURL*>(curl_);
    Response r;
    r.got.limit = ranges_ ? last - first + 1 : kMaxWholeBytes;
    if (size_ == 0 && requests_ == 0) r.got.limit = kMaxWholeBytes;  // the first: may be the whole file
    const std::string range = std::to_string(first) + "-" + std::to_string(last);
    curl_easy_setopt(c, CURLOPT_URL, url_.c_str());
    curl_easy_setopt(c, CURLOPT_RANGE, range.c_str());
    curl_easy_setopt(c, CURLOPT_FOLLOWLOCATION, 1L);
    curl_easy_setopt(c, CURLOPT_MAXREDIRS, 5L);
    curl_easy_setopt(c, CURLOPT_NOSIGNAL, 1L);
    curl_easy_setopt(c, CURLOPT_CONNECTTIMEOUT, 15L);
    curl_easy_setopt(c, CURLOPT_LOW_SPEED_LIMIT, 1L);  // no hang: under a byte a second for 30 s fails
    curl_easy_setopt(c, CURLOPT_LOW_SPEED_TIME, 30L);
    curl_easy_setopt(c, CURLOPT_WRITEFUNCTION, onBody);
    curl_easy_setopt(c, CURLOPT_WRITEDATA, &r.got);
    curl_easy_setopt(c, CURLOPT_HEADERFUNCTION, onHeader);
    curl_easy_setopt(c, CURLOPT_HEADERDATA, &r.got);
    curl_easy_setopt(c, CURLOPT_USERAGENT, "stripview");
    const CURLcode rc = curl_easy_perform(c);
    ++requests_;
    fetched_ += r.got.body.size();
    curl_easy_getinfo(c, CURLINFO_RESPONSE_CODE, &r.status);
    const std::string name = printable(url_);
    if (rc == CURLE_WRITE_ERROR && r.got.overLimit)
        throw HttpError(name + ": the server ignores Range requests (it sent the whole file, not bytes " + range +
                            ") and the file is larger than the " + std::to_string(kMaxWholeBytes >> 20) +
                            " MB read whole: serve it with range support (docs/web-viewer.md, \"Serving\")",
                        true);
    if (rc != CURLE_OK) throw HttpError(name + ": " + curl_easy_strerror(rc), false);
    if (r.status >= 400)
        throw HttpError(name + ": HTTP " + std::to_string(r.status) +
                            (r.status == 404 ? " Not Found" : r.status == 403 ? " Forbidden" : ""),
                        r.status < 500);
    // The same file as at the first response, or an error: never a mix of two files.
    if (requests_ > 1 && ((!etag_.empty() && r.got.etag != etag_) ||
                          (!lastModified_.empty() && r.got.lastModified != lastModified_)))
        throw HttpError(name + ": the file changed on the server while it was read (ETag " + etag_ + " -> " +
                            r.got.etag + ", Last-Modified " + lastModified_ + " -> " + r.got.lastModified + ")",
                        false);
    return r;
}

std::shared_ptr<HttpFile> HttpFile::open(const std::string& url) {
    std::shared_ptr<HttpFile> f(new HttpFile(url));
    Response r = f->get(0, kBlockBytes - 1);
    f->etag_ = r.got.etag;
    f->lastModified_ = r.got.lastModified;
    if (r.status == 206) {
        f->size_ = totalOf(r.got.contentRange);
        if (f->size_ == 0)
            throw HttpError(printable(url) + ": the server gave no size (Content-Range: " + r.got.contentRange + ")",
                            false);
    } else if (r.status == 416) {  // nothing at byte 0: an empty file
        f->size_ = 0;
        return f;
    } else {  // 200: the whole file came (it was small enough)
        f->ranges_ = false;
        f->size_ = r.got.body.size();
        std::cerr << "stripview: " << printable(url) << ": the server ignores Range requests; read whole ("
                  << f->size_ << " bytes)\n";
    }
    f->blocks_.push_front(Block{0, std::move(r.got.body)});
    return f;
}

const HttpFile::Block& HttpFile::blockAt(uint64_t offset, uint64_t wanted) {
    for (auto it = blocks_.begin(); it != blocks_.end(); ++it)
        if (offset >= it->offset && offset < it->offset + it->bytes.size()) {
            blocks_.splice(blocks_.begin(), blocks_, it);  // most recent first
            return blocks_.front();
        }
    if (!ranges_) throw HttpError(printable(url_) + ": read past the file read whole", false);
    // Whole blocks around what is wanted: a header read field by field is one request.
    const uint64_t first = offset / kBlockBytes * kBlockBytes;
    const uint64_t end = std::min(size_, std::max(first + kBlockBytes, (offset + wanted + kBlockBytes - 1) /
                                                                           kBlockBytes * kBlockBytes));
    Response r = get(first, end - 1);
    if (r.status != 206 || r.got.body.size() != end - first)
        throw HttpError(printable(url_) + ": asked for bytes " + std::to_string(first) + "-" + std::to_string(end - 1) +
                            ", got HTTP " + std::to_string(r.status) + " with " +
                            std::to_string(r.got.body.size()) + " bytes",
                        false);
    blocks_.push_front(Block{first, std::move(r.got.body)});
    // A few blocks kept; a large one (a whole frame) only while it is the newest.
    uint64_t kept = 0;
    size_t count = 0;
    for (auto it = blocks_.begin(); it != blocks_.end();) {
        kept += it->bytes.size();
        if (++count > 1 && (count > kCachedBlocks || kept > kCachedBlocks * kBlockBytes)) it = blocks_.erase(it);
        else ++it;
    }
    return blocks_.front();
}

size_t HttpFile::readAt(uint64_t offset, void* dst, size_t n) {
    size_t done = 0;
    while (done < n && offset + done < size_) {
        const Block& b = blockAt(offset + done, n - done);
        const uint64_t at = offset + done - b.offset;
        const size_t k = size_t(std::min<uint64_t>(n - done, b.bytes.size() - at));
        std::memcpy(static_cast<unsigned char*>(dst) + done, b.bytes.data() + at, k);
        done += k;
    }
    return done;
}

}  // namespace stripview
