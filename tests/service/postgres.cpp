#include "postgres.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <pwd.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace ralign::test {

namespace {

namespace fs = std::filesystem;

bool is_root() { return geteuid() == 0; }

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// True once something accepts connections on 127.0.0.1:port.
bool accepts(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(static_cast<uint16_t>(port));
  const bool ok = connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  close(fd);
  return ok;
}

}  // namespace

std::string postgres_bin_dir() {
  std::error_code ec;
  for (const auto& v : fs::directory_iterator("/usr/lib/postgresql", ec)) {
    if (fs::exists(v.path() / "bin" / "initdb")) return (v.path() / "bin").string();
  }
  return {};
}

int free_port() {
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  if (bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    close(fd);
    throw std::runtime_error("free_port: cannot bind 127.0.0.1:0");
  }
  close(fd);
  return ntohs(a.sin_port);
}

std::vector<std::string> PostgresCluster::as_postgres(std::vector<std::string> argv) const {
  if (!is_root()) return argv;
  argv.insert(argv.begin(), {"/usr/sbin/runuser", "-u", "postgres", "--"});
  return argv;
}

PostgresCluster::PostgresCluster() : dir_(std::make_unique<TempDir>()), bin_(postgres_bin_dir()) {
  if (bin_.empty()) throw std::runtime_error("PostgreSQL is not installed");
  data_ = dir_->path() + "/data";
  if (is_root()) {
    const passwd* pw = getpwnam("postgres");
    if (!pw || chown(dir_->path().c_str(), pw->pw_uid, pw->pw_gid) != 0) {
      throw std::runtime_error("cannot give " + dir_->path() + " to the postgres user");
    }
  }
  const ProcessResult init = run_process(
      as_postgres({bin_ + "/initdb", "-D", data_, "-A", "trust", "-U", "postgres", "-N"}));
  if (init.exit_code != 0) throw std::runtime_error("initdb failed: " + init.out);
  port_ = free_port();
  start();
  const ProcessResult db =
      run_process({"/usr/bin/psql", "-h", "127.0.0.1", "-p", std::to_string(port_), "-U",
                   "postgres", "-q", "-c", "CREATE DATABASE ralign"});
  if (db.exit_code != 0) throw std::runtime_error("CREATE DATABASE failed: " + db.out);
}

PostgresCluster::~PostgresCluster() {
  if (running_) stop();
}

std::string PostgresCluster::url() const {
  return "postgresql://postgres@127.0.0.1:" + std::to_string(port_) + "/ralign";
}

void PostgresCluster::start() {
  const std::string options = "-p " + std::to_string(port_) + " -k " + dir_->path() +
                              " -c listen_addresses=127.0.0.1 -c max_connections=60";
  const ProcessResult r = run_process(as_postgres(
      {bin_ + "/pg_ctl", "-D", data_, "-o", options, "-l", dir_->path() + "/log", "-w", "start"}));
  if (r.exit_code != 0) {
    throw std::runtime_error("pg_ctl start failed: " + r.out + read_file(dir_->path() + "/log"));
  }
  running_ = true;
}

void PostgresCluster::stop() {
  run_process(as_postgres({bin_ + "/pg_ctl", "-D", data_, "-m", "fast", "-w", "stop"}));
  running_ = false;
}

std::string PostgresCluster::sql(const std::string& statement) const {
  return run_process({"/usr/bin/psql", "-h", "127.0.0.1", "-p", std::to_string(port_), "-U",
                      "postgres", "-d", "ralign", "-At", "-c", statement})
      .out;
}

std::string Haproxy::binary() {
  for (const char* p : {"/usr/sbin/haproxy", "/usr/bin/haproxy"}) {
    if (access(p, X_OK) == 0) return p;
  }
  return {};
}

Haproxy::Haproxy(const std::vector<Backend>& backends) {
  if (binary().empty()) throw std::runtime_error("HAProxy is not installed");
  port_ = free_port();
  const std::string config = std::string(RALIGN_SOURCE_DIR) + "/docker/haproxy.cfg";
  pid_ = fork();
  if (pid_ == 0) {
    setenv("RALIGN_PROXY_BIND", ("127.0.0.1:" + std::to_string(port_)).c_str(), 1);
    setenv("RALIGN_PROXY_STATS", ("127.0.0.1:" + std::to_string(free_port())).c_str(), 1);
    // Backends the test does not name point at a port nothing listens on:
    // HAProxy keeps them down.
    for (std::size_t k = 0; k < 3; ++k) {
      const std::string n = "RALIGN_REPLICA_" + std::to_string(k + 1);
      const bool given = k < backends.size();
      setenv(n.c_str(), given ? backends[k].address.c_str() : "127.0.0.1:1", 1);
      setenv((n + "_HEALTH_PORT").c_str(),
             given ? std::to_string(backends[k].health_port).c_str() : "1", 1);
    }
    const std::string bin = binary();
    execl(bin.c_str(), bin.c_str(), "-q", "-db", "-f", config.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!accepts(port_)) {
    if (std::chrono::steady_clock::now() > until) throw std::runtime_error("HAProxy did not start");
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

Haproxy::~Haproxy() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGTERM);
  waitpid(pid_, nullptr, 0);
}

}  // namespace ralign::test
