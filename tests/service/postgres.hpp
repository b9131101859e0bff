// A throw-away PostgreSQL cluster on loopback, for the tests of the shared
// store (NOTES.md's recipe): initdb in a temporary directory (as the
// postgres user when the tests run as root, since initdb refuses root),
// started on a free port of 127.0.0.1, with one database; stopped and
// removed by the destructor. Also HAProxy, with the repository's
// docker/haproxy.cfg, in front of servers on loopback.
#pragma once

#include <sys/types.h>

#include <memory>
#include <string>
#include <vector>

#include "support.hpp"

namespace ralign::test {

// The directory of PostgreSQL's server binaries (initdb, pg_ctl), "" when
// none is installed.
std::string postgres_bin_dir();
// A free TCP port of 127.0.0.1 (bound, read, closed: free a moment later).
int free_port();

class PostgresCluster {
 public:
  // initdb and start; throws std::runtime_error with the log when it cannot.
  PostgresCluster();
  ~PostgresCluster();
  PostgresCluster(const PostgresCluster&) = delete;
  PostgresCluster& operator=(const PostgresCluster&) = delete;

  // postgresql://postgres@127.0.0.1:PORT/ralign
  std::string url() const;
  int port() const { return port_; }
  // pg_ctl stop -m fast (every connection is closed) and start again.
  void stop();
  void start();
  // One SQL statement through psql; its output (tuples only, unaligned).
  std::string sql(const std::string& statement) const;

 private:
  std::vector<std::string> as_postgres(std::vector<std::string> argv) const;
  std::unique_ptr<TempDir> dir_;
  std::string bin_, data_;
  int port_ = 0;
  bool running_ = false;
};

// haproxy -f docker/haproxy.cfg, its backends the servers given (gRPC
// address and health port each, RALIGN_REPLICA_n and
// RALIGN_REPLICA_n_HEALTH_PORT), listening on a free port of 127.0.0.1.
class Haproxy {
 public:
  struct Backend {
    std::string address;  // host:port of the gRPC listener
    int health_port = 0;  // the server's --metrics-listen port (GET /healthz)
  };
  static std::string binary();  // "" when not installed
  explicit Haproxy(const std::vector<Backend>& backends);
  ~Haproxy();
  Haproxy(const Haproxy&) = delete;
  Haproxy& operator=(const Haproxy&) = delete;
  std::string address() const { return "127.0.0.1:" + std::to_string(port_); }

 private:
  pid_t pid_ = -1;
  int port_ = 0;
};

}  // namespace ralign::test
