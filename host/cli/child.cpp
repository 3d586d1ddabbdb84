// child.cpp - see child.hpp.
#include "child.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>

#include "fk_kernel.hpp"

namespace kh::cli {

namespace fs = std::filesystem;

DirLock::DirLock(const std::string& dir)
{
    std::error_code ec;
    fs::create_directories(dir, ec);
    fd_ = open((fs::path(dir) / ".lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ >= 0 && flock(fd_, LOCK_EX) != 0) {
        close(fd_);
        fd_ = -1;
    }
}

DirLock::~DirLock()
{
    if (fd_ >= 0) {
        flock(fd_, LOCK_UN);
        close(fd_);
    }
}

namespace {

// Verilator's runtime objects, the same for every model built here (one Verilator, one set of
// flags): compiled by the first build, kept in the cache and copied into each later build's
// object directory, where make finds them newer than their sources and the model's makefile.
// verilated.cpp alone took about 3 s of each build's compile.
const char* const kRuntime[] = {"verilated.o", "verilated_threads.o"};
// Verilator's makefile compiles at -Os; -O1 compiles in about half the time and the code that
// runs once (its *__Slow files) needs no optimisation at all
const char* const kMakeFlags = "OPT_FAST=-O1 OPT_SLOW=-O0 OPT_GLOBAL=-O1";

// the cache directory of the runtime objects for this Verilator and these flags
fs::path runtime_dir(const std::string& extra)
{
    std::string version;
    if (FILE* p = popen("verilator --version 2>/dev/null", "r")) {
        char buf[256];
        while (std::fgets(buf, sizeof buf, p))
            version += buf;
        pclose(p);
    }
    char key[17];
    std::snprintf(key, sizeof key, "%016llx",
                  static_cast<unsigned long long>(fnv1a(version + "\n" + kMakeFlags + "\n" + extra)));
    return fs::path(KH_CACHE_DIR) / "verilated" / key;
}

}  // namespace

bool verilate_once(const std::string& dir, const std::string& exe_name, const std::string& top,
                   const std::string& top_v, const std::string& ydir, const std::string& driver_cpp,
                   const std::string& what, std::string& error, const std::string& extra)
{
    if (fs::exists(fs::path(dir) / exe_name))
        return true;
    std::fprintf(stderr, "kinhls: building %s with Verilator (once; cached in %s)\n", what.c_str(), dir.c_str());
    const std::string log = (fs::path(dir) / ("verilator_" + exe_name + ".log")).string();
    const std::string obj = "obj_" + exe_name;
    const fs::path objdir = fs::path(dir) / obj;
    const std::string failed = "building " + what + " failed (is verilator installed? scripts/deps.sh); log: " + log;
    // 1. the model's C++ and makefile
    const std::string gen = "cd " + shell_quote(dir) + " && verilator --cc --exe -O3 --top-module " + top +
                            " --Mdir " + obj + " -o " + exe_name + " -y " + shell_quote(ydir) + extra + " " +
                            shell_quote(top_v) + " " + shell_quote(driver_cpp) + " > " + shell_quote(log) + " 2>&1";
    if (std::system(gen.c_str()) != 0) {
        error = failed;
        return false;
    }
    // 2. the runtime objects of an earlier build, if there are any, newer than that makefile
    const fs::path rt = runtime_dir(extra);
    std::error_code ec;
    for (const char* f : kRuntime)
        if (fs::exists(rt / f) && fs::copy_file(rt / f, objdir / f, fs::copy_options::overwrite_existing, ec))
            fs::last_write_time(objdir / f, fs::file_time_type::clock::now(), ec);
    // 3. make, as verilator --build runs it
    const std::string make = "cd " + shell_quote(dir) + " && make -j 2 -C " + obj + " -f V" + top + ".mk " + kMakeFlags +
                             " >> " + shell_quote(log) + " 2>&1 && mv " + obj + "/" + exe_name + " .";
    if (std::system(make.c_str()) != 0 || !fs::exists(fs::path(dir) / exe_name)) {
        error = failed;
        return false;
    }
    // 4. this build's runtime objects for the next (written aside, then renamed: another kinhls
    // may be reading them)
    fs::create_directories(rt, ec);
    for (const char* f : kRuntime) {
        if (fs::exists(rt / f) || !fs::exists(objdir / f))
            continue;
        const fs::path tmp = rt / (std::string(f) + "." + std::to_string(getpid()));
        if (fs::copy_file(objdir / f, tmp, fs::copy_options::overwrite_existing, ec))
            fs::rename(tmp, rt / f, ec);
    }
    return true;
}

std::unique_ptr<Child> Child::start(const std::string& exe, std::string& error)
{
    int in_pipe[2], out_pipe[2];
    if (pipe(in_pipe) != 0 || pipe(out_pipe) != 0) {
        error = "cannot create pipes for the simulated core";
        return nullptr;
    }
    const pid_t pid = fork();
    if (pid < 0) {
        error = "cannot start the simulated core";
        return nullptr;
    }
    if (pid == 0) {
        dup2(in_pipe[0], 0);
        dup2(out_pipe[1], 1);
        close(in_pipe[1]);
        close(out_pipe[0]);
        execl(exe.c_str(), exe.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    close(in_pipe[0]);
    close(out_pipe[1]);
    std::signal(SIGPIPE, SIG_IGN);  // a dead child is reported by exchange(), not by a signal
    return std::unique_ptr<Child>(new Child(pid, fdopen(in_pipe[1], "w"), fdopen(out_pipe[0], "r")));
}

Child::~Child()
{
    std::fclose(to_);  // end of input: the driver exits
    std::fclose(from_);
    int st = 0;
    waitpid(pid_, &st, 0);
}

bool Child::exchange(const std::string& line, std::string& reply, std::string& error)
{
    std::fprintf(to_, "%s\n", line.c_str());
    std::fflush(to_);
    char buf[2048];
    if (!std::fgets(buf, sizeof buf, from_)) {
        error = "the simulated core exited";
        return false;
    }
    reply = buf;
    if (reply.rfind("timeout", 0) == 0) {
        error = "the simulated core did not answer (timeout)";
        return false;
    }
    return true;
}

}  // namespace kh::cli
