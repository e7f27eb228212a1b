// The grader's test server: see serve.hpp (protocol) and grader/README.md.
#include "server/serve.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#ifndef RASTERLAB_CATCH2_MAJOR
#error "RASTERLAB_CATCH2_MAJOR is not defined: link with rasterlab_catch2 (tests/CMakeLists.txt)"
#endif

namespace rasterlab::test {
namespace {

struct Request {
    long seq = 0;
    int fd_number = 0;  // where the child finds the XML file
    std::string spec, nonce;
    long cpu = 10;
    long long as = 0, fsize = 0;
    long nproc = 64;
    long wall_ms = 10000;
    bool kill_all = false;
    std::string scratch, report_base;  // the test's scratch folder (made if missing)
    int remote_fd_number = -1;         // where the child finds the lab server's socket (if any)
};

bool send_line(int fd, const std::string& s) {
    return ::send(fd, s.data(), s.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(s.size());
}

// One RUN message and its descriptors (the XML file's; the lab server's socket, when the
// message has the 14th field); false on end of stream or a malformed message.
bool receive(int control, Request& req, int& xml_fd, int& remote_fd, bool& eof) {
    std::vector<char> buf(16384);
    alignas(cmsghdr) char cbuf[CMSG_SPACE(2 * sizeof(int))];
    iovec iov{buf.data(), buf.size()};
    msghdr msg{};
    msg.msg_iov = &iov;
    msg.msg_iovlen = 1;
    msg.msg_control = cbuf;
    msg.msg_controllen = sizeof cbuf;
    xml_fd = -1;
    remote_fd = -1;
    eof = false;
    ssize_t n;
    do {
        n = ::recvmsg(control, &msg, MSG_CMSG_CLOEXEC);
    } while (n < 0 && errno == EINTR);
    if (n <= 0) {
        eof = true;
        return false;
    }
    for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c; c = CMSG_NXTHDR(&msg, c))
        if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_RIGHTS) {
            if (c->cmsg_len >= CMSG_LEN(sizeof(int))) std::memcpy(&xml_fd, CMSG_DATA(c), sizeof(int));
            if (c->cmsg_len >= CMSG_LEN(2 * sizeof(int)))
                std::memcpy(&remote_fd, CMSG_DATA(c) + sizeof(int), sizeof(int));
        }
    std::vector<std::string> f;
    std::string cur;
    for (ssize_t i = 0; i < n; ++i) {
        if (buf[static_cast<std::size_t>(i)] == '\n') {
            f.push_back(cur);
            cur.clear();
        } else {
            cur += buf[static_cast<std::size_t>(i)];
        }
    }
    if ((f.size() != 13 && f.size() != 14) || f[0] != "RUN" || xml_fd < 0) return false;
    if ((f.size() == 14) != (remote_fd >= 0)) return false;
    try {
        req.seq = std::stol(f[1]);
        req.fd_number = std::stoi(f[2]);
        req.spec = f[3];
        req.nonce = f[4];
        req.cpu = std::stol(f[5]);
        req.as = std::stoll(f[6]);
        req.fsize = std::stoll(f[7]);
        req.nproc = std::stol(f[8]);
        req.wall_ms = std::stol(f[9]);
        req.kill_all = f[10] == "1";
        req.scratch = f[11];
        req.report_base = f[12];
        if (f.size() == 14) req.remote_fd_number = std::stoi(f[13]);
    } catch (const std::exception&) {
        return false;
    }
    if (req.remote_fd_number >= 0 &&
        (req.remote_fd_number <= 2 || req.remote_fd_number >= 256 || req.remote_fd_number == control ||
         req.remote_fd_number == req.fd_number))
        return false;
    return req.fd_number > 2 && req.fd_number < 256 && req.fd_number != control;
}

// Puts `fd` at descriptor `number`, inherited (not close-on-exec).
bool place_fd(int fd, int number) {
    if (fd == number) return ::fcntl(fd, F_SETFD, 0) == 0;
    if (::dup2(fd, number) < 0) return false;
    ::close(fd);
    return true;
}

void limit(int what, rlim_t soft, rlim_t hard) {
    const rlimit r{soft, hard};
    ::setrlimit(what, &r);
}

// In the forked child: limits, identity of the test's files, then one Catch2 run. Never returns.
[[noreturn]] void run_child(const Request& req, int xml_fd, int remote_fd, int control, const char* argv0,
                            RunCatch run) {
    ::setpgid(0, 0);
    ::close(control);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::signal(SIGCHLD, SIG_DFL);
    limit(RLIMIT_CORE, 0, 0);
    limit(RLIMIT_CPU, static_cast<rlim_t>(req.cpu), static_cast<rlim_t>(req.cpu + 1));
    if (req.as > 0) limit(RLIMIT_AS, static_cast<rlim_t>(req.as), static_cast<rlim_t>(req.as));
    if (req.fsize > 0) limit(RLIMIT_FSIZE, static_cast<rlim_t>(req.fsize), static_cast<rlim_t>(req.fsize));
    limit(RLIMIT_NPROC, static_cast<rlim_t>(req.nproc), static_cast<rlim_t>(req.nproc));
    limit(RLIMIT_NOFILE, 256, 256);
    const std::string& scratch = req.scratch;
    if ((::mkdir(scratch.c_str(), 0700) != 0 && errno != EEXIST) || ::chdir(scratch.c_str()) != 0) {
        std::fprintf(stderr, "grader test server: cannot make the scratch folder %s: %s\n", scratch.c_str(),
                     std::strerror(errno));
        ::_exit(126);
    }
    ::setenv("HOME", scratch.c_str(), 1);
    ::setenv("TMPDIR", scratch.c_str(), 1);
    ::setenv("RASTERLAB_SCRATCH", scratch.c_str(), 1);
    ::unsetenv("RASTERLAB_IMAGE_REPORT_DIR");
    if (!req.report_base.empty()) {
        const std::string report = req.report_base + "/" + std::to_string(req.seq);
        if (::mkdir(report.c_str(), 0700) == 0) ::setenv("RASTERLAB_IMAGE_REPORT_DIR", report.c_str(), 1);
    }
    ::unsetenv("RASTERLAB_REMOTE_FD");
    if (remote_fd >= 0) {
        // (moved out of the way first when it sits where the XML file goes)
        if (remote_fd == req.fd_number) {
            const int moved = ::fcntl(remote_fd, F_DUPFD_CLOEXEC, 3);
            if (moved < 0) ::_exit(126);
            ::close(remote_fd);
            remote_fd = moved;
        }
        if (xml_fd == req.remote_fd_number) {
            const int moved = ::fcntl(xml_fd, F_DUPFD_CLOEXEC, 3);
            if (moved < 0) ::_exit(126);
            ::close(xml_fd);
            xml_fd = moved;
        }
        if (!place_fd(remote_fd, req.remote_fd_number)) ::_exit(126);
        ::setenv("RASTERLAB_REMOTE_FD", std::to_string(req.remote_fd_number).c_str(), 1);
    }
    if (!place_fd(xml_fd, req.fd_number)) ::_exit(126);
    const std::string out = "/dev/fd/" + std::to_string(req.fd_number);
    // (Catch2 v3 renamed v2's "--use-colour no".)
#if RASTERLAB_CATCH2_MAJOR >= 3
    const char* no_colour[] = {"--colour-mode", "none"};
#else
    const char* no_colour[] = {"--use-colour", "no"};
#endif
    std::vector<std::string> args = {argv0,        req.spec,     "-r",      "xml", "-o", out, "-n", req.nonce,
                                     no_colour[0], no_colour[1], "--order", "decl"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    // exit() called by the code under test: end at once with its status (the report stays
    // incomplete, which the grader reports as such) instead of running the destructors of
    // the server's static objects in the middle of a Catch2 run (which can crash or hang).
    ::on_exit([](int status, void*) { ::_exit(status); }, nullptr);
    const int rc = run(static_cast<int>(args.size()), argv.data());
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    ::_exit(rc);  // no static destructors: the server's state belongs to the server
}

struct Ended {
    int status = 0;
    rusage ru{};
    bool timed_out = false;
    int wait_errno = 0;  // wait4 failed (it should not: it is our child); status is then meaningless
};

// Waits for the child until the wall-clock limit (SIGCHLD is blocked in the server).
Ended wait_child(pid_t pid, long wall_ms) {
    using clock = std::chrono::steady_clock;
    const auto deadline = clock::now() + std::chrono::milliseconds(wall_ms);
    sigset_t chld;
    sigemptyset(&chld);
    sigaddset(&chld, SIGCHLD);
    Ended e;
    for (;;) {
        const pid_t r = ::wait4(pid, &e.status, WNOHANG, &e.ru);
        if (r == pid) return e;
        if (r < 0 && errno != EINTR) {  // (should not happen: it is our child)
            e.wait_errno = errno;
            return e;
        }
        const auto left = std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - clock::now()).count();
        if (left <= 0) {
            ::kill(-pid, SIGKILL);
            ::kill(pid, SIGKILL);
            while (::wait4(pid, &e.status, 0, &e.ru) < 0 && errno == EINTR) {
            }
            e.timed_out = true;
            return e;
        }
        const long long step = std::min<long long>(left, 100'000'000LL);
        timespec ts{static_cast<time_t>(step / 1'000'000'000LL), static_cast<long>(step % 1'000'000'000LL)};
        ::sigtimedwait(&chld, nullptr, &ts);
    }
}

}  // namespace

int serve(int control, const char* argv0, RunCatch run) {
    ::fcntl(control, F_SETFD, FD_CLOEXEC);
    sigset_t chld;
    sigemptyset(&chld);
    sigaddset(&chld, SIGCHLD);
    ::sigprocmask(SIG_BLOCK, &chld, nullptr);
    if (!send_line(control, "READY " + std::to_string(::getpid()) + "\n")) return 3;
    for (;;) {
        Request req;
        int xml_fd = -1, remote_fd = -1;
        bool eof = false;
        if (!receive(control, req, xml_fd, remote_fd, eof)) {
            if (xml_fd >= 0) ::close(xml_fd);
            if (remote_fd >= 0) ::close(remote_fd);
            return eof ? 0 : 4;
        }
        std::cout.flush();
        std::fflush(nullptr);
        const pid_t pid = ::fork();
        if (pid < 0) {
            ::close(xml_fd);
            if (remote_fd >= 0) ::close(remote_fd);
            send_line(control, "DONE " + std::to_string(req.seq) + " error " + std::to_string(errno) + " 0 0 0\n");
            continue;
        }
        if (pid == 0) run_child(req, xml_fd, remote_fd, control, argv0, run);
        ::setpgid(pid, pid);  // (also done by the child: whichever runs first)
        ::close(xml_fd);
        if (remote_fd >= 0) ::close(remote_fd);
        const Ended e = wait_child(pid, req.wall_ms);
        ::kill(-pid, SIGKILL);                   // whatever it started in its group
        if (req.kill_all) ::kill(-1, SIGKILL);   // pid namespace: every process we may signal but us
        if (req.kill_all) {
            std::error_code ec;
            std::filesystem::remove_all(req.scratch, ec);
        }
        const double cpu = static_cast<double>(e.ru.ru_utime.tv_sec + e.ru.ru_stime.tv_sec) +
                           1e-6 * static_cast<double>(e.ru.ru_utime.tv_usec + e.ru.ru_stime.tv_usec);
        std::string how = e.wait_errno != 0       ? "wait_error " + std::to_string(e.wait_errno)
                          : WIFSIGNALED(e.status) ? "signal " + std::to_string(WTERMSIG(e.status))
                                                  : "exit " + std::to_string(WEXITSTATUS(e.status));
        char tail[96];
        std::snprintf(tail, sizeof tail, " %.3f %ld %d\n", cpu, static_cast<long>(e.ru.ru_maxrss), e.timed_out ? 1 : 0);
        if (!send_line(control, "DONE " + std::to_string(req.seq) + " " + how + tail)) return 5;
    }
}

}  // namespace rasterlab::test
