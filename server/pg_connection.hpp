// A few connections to PostgreSQL through libpq, for pg_store.cpp: typed
// parameters (bytea travels as bytes, not as escaped text), results in
// binary, and the errors sorted into the two that matter to a caller:
// StoreUnavailable (the database cannot be reached now: down, restarting,
// refusing connections; the connection is made again on its next use) and
// StorageError (anything else), each naming the database and libpq's reason.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "state_store.hpp"

struct pg_conn;
struct pg_result;

namespace ralign::server::pg {

// Parameters $1, $2, ... of one statement.
class Params {
 public:
  Params& text(std::string v);
  Params& bytes(std::string_view v);  // bytea
  Params& integer(long v);            // int8
  Params& real(double v);             // float8
  Params& boolean(bool v);
  Params& null_integer();
  Params& text_array(const std::vector<std::string>& v);  // text[]

 private:
  friend class Connection;
  Params& add(unsigned type, std::string value, bool binary, bool null = false);
  std::vector<unsigned> types_;
  std::vector<std::string> values_;
  std::vector<int> formats_;
  std::vector<bool> nulls_;
};

// One statement's rows, every column in binary.
class Result {
 public:
  explicit Result(pg_result* r) : r_(r) {}
  ~Result();
  Result(Result&& o) noexcept : r_(o.r_) { o.r_ = nullptr; }
  Result(const Result&) = delete;
  Result& operator=(const Result&) = delete;

  int rows() const;
  // Rows an UPDATE, INSERT or DELETE touched.
  long affected() const;
  bool null(int row, int col) const;
  std::string_view bytes(int row, int col) const;  // bytea, text
  std::string text(int row, int col) const { return std::string(bytes(row, col)); }
  long integer(int row, int col) const;  // int8
  bool boolean(int row, int col) const;

 private:
  pg_result* r_;
};

class Connection {
 public:
  // Connects now, with `setting` (name=value) for the connection's session;
  // StoreUnavailable when the database cannot be reached.
  Connection(const std::string& url, const std::string& where, const std::string& setting = {});
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  Result exec(const char* sql, const Params& params = {});
  // Statements without parameters or rows (BEGIN, COMMIT, DDL), several at once.
  void run(const char* sql);
  // False once the connection broke; the pool then makes a new one.
  bool healthy() const;
  // healthy(), after reading what the database sent meanwhile: an idle
  // connection that the database closed (a restart) is found out here,
  // before a statement fails on it.
  bool alive();

 private:
  [[noreturn]] void fail(pg_result* r, const char* sql);
  pg_conn* c_ = nullptr;
  const std::string where_;
  bool broken_ = false;
};

// Up to `size` connections, made when first needed and again after they break.
class Pool {
 public:
  // `setting`: a name=value every connection sets (Connection).
  Pool(std::string url, std::string where, int size, std::string setting = {});
  ~Pool();

  // A connection for one unit of work; back to the pool when destroyed.
  class Lease {
   public:
    Lease(Pool& pool, std::unique_ptr<Connection> c) : pool_(pool), c_(std::move(c)) {}
    ~Lease();
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    Connection* operator->() { return c_.get(); }
    Connection& operator*() { return *c_; }

   private:
    Pool& pool_;
    std::unique_ptr<Connection> c_;
  };
  Lease get();
  const std::string& where() const { return where_; }

 private:
  void give_back(std::unique_ptr<Connection> c);
  const std::string url_, where_;
  const int size_;
  const std::string setting_;
  std::mutex mutex_;
  std::condition_variable freed_;
  std::vector<std::unique_ptr<Connection>> idle_;
  int out_ = 0;  // connections lent or being made
};

// BEGIN ... COMMIT on one connection, rolled back unless commit() is reached.
class Transaction {
 public:
  explicit Transaction(Connection& c);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit();

 private:
  Connection& c_;
  bool open_ = true;
};

// The URL without its password, for logs.
std::string redacted(const std::string& url);

}  // namespace ralign::server::pg
