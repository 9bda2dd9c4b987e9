// Temporary files and folders that an interrupt (SIGINT, SIGTERM, SIGHUP, SIGQUIT) must not
// leave behind.
//
// How to use:
//   installInterruptCleanup();                 // once, in main()
//   RegisteredTemporary t(path);               // after creating the file (or folder) at `path`
//   ...                                         // Ctrl-C now removes `path`, exit status 130
//   t.release();                               // when the file became a real output (or
//                                              // the destructor: it unregisters, never deletes)
//
// The handler only walks a table of C strings and calls unlink(2), then rmdir(2) (a folder goes
// once the files registered in it are gone), and _exit(2), all async-signal-safe; it then
// exits with 128 + the signal number (130 for SIGINT, 143 for SIGTERM, 129 for SIGHUP, 131 for
// SIGQUIT), the status a shell reports for a command that a signal ended. The table grows in
// chunks that are never freed, so registering is not limited in count. Registration and the
// handler assume one thread registers (the CLI's main thread). In the browser build there are
// no signals: installInterruptCleanup does nothing.
#pragma once

#include <string>

namespace stripview {

void installInterruptCleanup();

class RegisteredTemporary {
public:
    RegisteredTemporary() = default;
    explicit RegisteredTemporary(const std::string& path);
    ~RegisteredTemporary() { release(); }
    RegisteredTemporary(RegisteredTemporary&& o) noexcept : slot_(o.slot_) { o.slot_ = nullptr; }
    RegisteredTemporary& operator=(RegisteredTemporary&& o) noexcept;
    RegisteredTemporary(const RegisteredTemporary&) = delete;
    RegisteredTemporary& operator=(const RegisteredTemporary&) = delete;

    // Unregisters (the file stays where it is).
    void release();

private:
    void* slot_ = nullptr;  // a std::atomic<char*> of the table
};

// SIGINT, SIGTERM, SIGHUP and SIGQUIT held back for its lifetime (delivered when it ends), so that creating a
// file and registering it is one step for the handler: it never sees the file unregistered.
class InterruptsHeld {
public:
    InterruptsHeld();
    ~InterruptsHeld();
    InterruptsHeld(const InterruptsHeld&) = delete;
    InterruptsHeld& operator=(const InterruptsHeld&) = delete;

private:
    unsigned char saved_[128];  // the previous sigset_t (this header includes no POSIX one)
};

// How many paths are registered now (for tests).
size_t registeredTemporaryCount();

}  // namespace stripview
