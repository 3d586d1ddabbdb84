// child.hpp - what the generated backends of kinhls share: a lock on a cache directory (two
// kinhls runs that need the same kernel generate it once, the second waits), a Verilator model
// built once into the cache around a driver program (host/cli/*_rtl_driver.cpp), and that
// program run as a child process spoken to one line at a time.
#pragma once

#include <sys/types.h>

#include <cstdio>
#include <memory>
#include <string>

namespace kh::cli {

// Holds an exclusive lock on dir/.lock (creating dir) while it lives; without a lock file (a
// read-only cache) it holds nothing, and the cache works as before.
class DirLock {
public:
    explicit DirLock(const std::string& dir);
    ~DirLock();
    DirLock(const DirLock&) = delete;
    DirLock& operator=(const DirLock&) = delete;

private:
    int fd_ = -1;
};

// Verilates top (file top_v, other modules found in ydir) with driver_cpp into dir/exe_name,
// unless it is there; what says what is built (the message on stderr); extra: more Verilator
// arguments, already quoted. false with a message.
bool verilate_once(const std::string& dir, const std::string& exe_name, const std::string& top,
                   const std::string& top_v, const std::string& ydir, const std::string& driver_cpp,
                   const std::string& what, std::string& error, const std::string& extra = "");

class Child {
public:
    // Starts exe with pipes on its stdin and stdout; nullptr with a message.
    static std::unique_ptr<Child> start(const std::string& exe, std::string& error);
    ~Child();
    // Writes one line, reads one back; false with a message if the child exited, answered
    // "timeout" (its core did not answer) or nothing.
    bool exchange(const std::string& line, std::string& reply, std::string& error);

private:
    Child(pid_t pid, FILE* to, FILE* from) : pid_(pid), to_(to), from_(from) {}
    pid_t pid_;
    FILE *to_, *from_;
};

}  // namespace kh::cli
