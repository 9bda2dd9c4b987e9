#include "io/interrupt.hpp"

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <new>

#ifndef __EMSCRIPTEN__
#include <signal.h>
#include <unistd.h>
#endif

namespace stripview {

namespace {

constexpr size_t kChunkSlots = 128;

struct Chunk {
    std::atomic<char*> slots[kChunkSlots];
    std::atomic<Chunk*> next{nullptr};
    Chunk() {
        for (auto& s : slots) s.store(nullptr);
    }
};

Chunk& firstChunk() {
    static Chunk first;  // constructed before any handler can run: installInterruptCleanup touches it
    return first;
}

std::atomic<char*>* claimSlot(char* path) {
    for (Chunk* c = &firstChunk();;) {
        for (auto& s : c->slots) {
            char* expected = nullptr;
            if (s.compare_exchange_strong(expected, path)) return &s;
        }
        Chunk* next = c->next.load();
        if (!next) {
            Chunk* fresh = new Chunk;  // never freed: the handler may be walking it
            if (c->next.compare_exchange_strong(next, fresh))
                next = fresh;
            else
                delete fresh;
        }
        c = next;
    }
}

#ifndef __EMSCRIPTEN__
// The signals that end a run: Ctrl-C, kill, a closed terminal, Ctrl-\.
constexpr int kEndingSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};

extern "C" void removeTemporariesAndExit(int sig) {
    // Files first, then folders (rmdir removes a folder only once its files are gone).
    for (Chunk* c = &firstChunk(); c; c = c->next.load())
        for (auto& s : c->slots)
            if (char* p = s.load()) ::unlink(p);
    for (Chunk* c = &firstChunk(); c; c = c->next.load())
        for (auto& s : c->slots)
            if (char* p = s.load()) ::rmdir(p);
    static const char kMessage[] = "stripview: interrupted\n";
    ssize_t ignored = ::write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
    (void)ignored;
    ::_exit(128 + sig);
}
#endif

}  // namespace

void installInterruptCleanup() {
    (void)firstChunk();
#ifndef __EMSCRIPTEN__
    struct sigaction sa {};
    sa.sa_handler = removeTemporariesAndExit;
    sigemptyset(&sa.sa_mask);
    for (int sig : kEndingSignals) sigaddset(&sa.sa_mask, sig);
    for (int sig : kEndingSignals) {
        struct sigaction old {};
        // A shell that started us in the background with SIGINT ignored keeps it ignored.
        if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
        ::sigaction(sig, &sa, nullptr);
    }
#endif
}

RegisteredTemporary::RegisteredTemporary(const std::string& path) {
    char* copy = static_cast<char*>(std::malloc(path.size() + 1));
    if (!copy) throw std::bad_alloc();
    std::memcpy(copy, path.c_str(), path.size() + 1);
    slot_ = claimSlot(copy);
}

RegisteredTemporary& RegisteredTemporary::operator=(RegisteredTemporary&& o) noexcept {
    if (this != &o) {
        release();
        slot_ = o.slot_;
        o.slot_ = nullptr;
    }
    return *this;
}

void RegisteredTemporary::release() {
    if (!slot_) return;
    std::free(static_cast<std::atomic<char*>*>(slot_)->exchange(nullptr));
    slot_ = nullptr;
}

size_t registeredTemporaryCount() {
    size_t n = 0;
    for (Chunk* c = &firstChunk(); c; c = c->next.load())
        for (auto& s : c->slots) n += s.load() != nullptr;
    return n;
}

#ifndef __EMSCRIPTEN__
InterruptsHeld::InterruptsHeld() {
    static_assert(sizeof(sigset_t) <= sizeof saved_, "a sigset_t fits");
    sigset_t held;
    sigemptyset(&held);
    for (int sig : kEndingSignals) sigaddset(&held, sig);
    sigprocmask(SIG_BLOCK, &held, reinterpret_cast<sigset_t*>(saved_));
}
InterruptsHeld::~InterruptsHeld() { sigprocmask(SIG_SETMASK, reinterpret_cast<sigset_t*>(saved_), nullptr); }
#else
InterruptsHeld::InterruptsHeld() : saved_{} {}
InterruptsHeld::~InterruptsHeld() = default;
#endif

}  // namespace stripview
