// The real ralign-server for the service benchmarks: started on a free
// loopback port with the arguments given, stopped (SIGTERM) when destroyed.
// Also its resident memory, from /proc, and a temporary state directory.
#pragma once

#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace ralign::bench {

class Server {
 public:
  explicit Server(const std::vector<std::string>& args = {}) {
    int out[2];
    if (pipe(out) != 0) throw std::runtime_error("pipe");
    const auto t0 = std::chrono::steady_clock::now();
    pid_ = fork();
    if (pid_ == 0) {
      dup2(out[1], 1);
      std::vector<std::string> argv = {RALIGN_SERVER, "--listen", "127.0.0.1:0", "--log-level",
                                       "warn"};
      argv.insert(argv.end(), args.begin(), args.end());
      std::vector<char*> c;
      for (auto& a : argv) c.push_back(a.data());
      c.push_back(nullptr);
      execv(c[0], c.data());
      _exit(127);
    }
    close(out[1]);
    FILE* f = fdopen(out[0], "r");
    char line[256] = {0};
    if (!fgets(line, sizeof line, f)) throw std::runtime_error("ralign-server did not start");
    started_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    fclose(f);
    address_ = std::string(line).substr(std::string(line).rfind(' ') + 1);
    address_.erase(address_.find_last_not_of("\r\n") + 1);
  }
  ~Server() { stop(); }
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  const std::string& address() const { return address_; }
  // Seconds from fork to "listening on": start-up, restoring the sessions included.
  double seconds_to_listen() const { return started_; }
  void stop() {
    if (pid_ <= 0) return;
    kill(pid_, SIGTERM);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }
  // CPU seconds the server has used, user and system (/proc/PID/stat).
  double cpu_seconds() const {
    std::ifstream in("/proc/" + std::to_string(pid_) + "/stat");
    std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::istringstream fields(stat.substr(stat.rfind(')') + 2));
    std::string f;
    long utime = 0, stime = 0;
    for (int k = 3; fields >> f; ++k) {
      if (k == 14) utime = std::stol(f);
      if (k == 15) {
        stime = std::stol(f);
        break;
      }
    }
    return static_cast<double>(utime + stime) / sysconf(_SC_CLK_TCK);
  }
  // A field of /proc/PID/status in MiB ("VmRSS", "VmHWM").
  double status_mib(const std::string& field) const {
    std::ifstream in("/proc/" + std::to_string(pid_) + "/status");
    for (std::string line; std::getline(in, line);) {
      if (line.rfind(field + ":", 0) == 0) return std::stod(line.substr(field.size() + 1)) / 1024;
    }
    return -1;
  }

 private:
  pid_t pid_ = -1;
  std::string address_;
  double started_ = 0;
};

// A new directory under /tmp, removed with its content.
class TempDir {
 public:
  TempDir() {
    std::string p = (std::filesystem::temp_directory_path() / "ralign-bench-XXXXXX").string();
    if (!mkdtemp(p.data())) throw std::runtime_error("mkdtemp");
    path_ = p;
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace ralign::bench
