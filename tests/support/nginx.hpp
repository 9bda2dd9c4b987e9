// A real nginx (Debian's) on 127.0.0.1 for tests that read results over HTTP, started by
// scripts/serve-web.sh (the configuration users run) and stopped with the object.
//
//   test::Nginx web(resultsDir);              // web.skip: no nginx here
//   web.url("a.svr");                         // http://127.0.0.1:PORT/runs/a.svr
//   web.bytesSent("a.svr");                   // body bytes served for it (access.log)
#pragma once

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "support/temp_dir.hpp"

namespace stripview::test {

class Nginx {
public:
    explicit Nginx(const std::string& results, bool ranges = true) {
        if (::access("/usr/sbin/nginx", X_OK) != 0) {
            skip = "nginx is not installed (Debian nginx-light)";
            return;
        }
        port_ = freePort();
        const std::string script = std::string(STRIPVIEW_SOURCE_DIR) + "/scripts/serve-web.sh";
        const std::string listen = "127.0.0.1:" + std::to_string(port_);
        pid_ = ::fork();
        if (pid_ == 0) {
            ::setpgid(0, 0);
            const int null = ::open("/dev/null", O_WRONLY);
            ::dup2(null, 2);
            if (ranges)
                ::execl("/bin/bash", "bash", script.c_str(), "--results", results.c_str(), "--site", results.c_str(),
                        "--listen", listen.c_str(), "--prefix", prefix_.path.c_str(), (char*)nullptr);
            else
                ::execl("/bin/bash", "bash", script.c_str(), "--results", results.c_str(), "--site", results.c_str(),
                        "--listen", listen.c_str(), "--prefix", prefix_.path.c_str(), "--no-ranges", (char*)nullptr);
            ::_exit(127);
        }
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
        while (!accepting() && std::chrono::steady_clock::now() < deadline)
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        if (!accepting()) skip = "nginx did not start (" + prefix_.path + "/error.log)";
    }
    ~Nginx() {
        if (pid_ > 0) {
            ::kill(-pid_, SIGTERM);
            ::kill(pid_, SIGTERM);
            ::waitpid(pid_, nullptr, 0);
        }
    }
    Nginx(const Nginx&) = delete;
    Nginx& operator=(const Nginx&) = delete;

    std::string url(const std::string& name) const {
        return "http://127.0.0.1:" + std::to_string(port_) + "/runs/" + name;
    }
    int port() const { return port_; }
    // The body bytes nginx sent for requests of /runs/NAME, and how many requests.
    uint64_t bytesSent(const std::string& name, size_t* requests = nullptr) const {
        std::ifstream log(prefix_.path + "/access.log");
        std::string line;
        uint64_t sum = 0;
        size_t n = 0;
        const std::string wanted = "\"GET /runs/" + name + " ";
        while (std::getline(log, line)) {
            if (line.find(wanted) == std::string::npos) continue;
            // ... "GET /runs/a.svr HTTP/1.1" 206 BYTES_SENT BODY_BYTES "RANGE"
            std::istringstream rest(line.substr(line.find("\" ", line.find(wanted) + 1) + 2));
            uint64_t status = 0, sent = 0, body = 0;
            rest >> status >> sent >> body;
            sum += body;
            ++n;
        }
        if (requests) *requests = n;
        return sum;
    }
    std::string skip;  // why there is no server ("" when there is)

private:
    static int freePort() {
        const int s = ::socket(AF_INET, SOCK_STREAM, 0);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        ::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
        socklen_t len = sizeof a;
        ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len);
        ::close(s);
        return ntohs(a.sin_port);
    }
    bool accepting() const {
        const int s = ::socket(AF_INET, SOCK_STREAM, 0);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_port = htons(uint16_t(port_));
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        const bool ok = ::connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
        ::close(s);
        return ok;
    }
    TempDir prefix_;
    int port_ = 0;
    pid_t pid_ = -1;
};

}  // namespace stripview::test
