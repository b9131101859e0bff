// Group commit: the writes of many sessions share one transaction. A
// writer queues its work; the first writer that finds no batch running
// takes every work queued, runs them in one transaction (each in a
// savepoint of its own, so that one work's failure undoes only that work)
// and commits once; the others wait for that commit. Under load a commit's
// fixed costs (the transaction, the sessions table's page written to the
// log) are paid once a batch instead of once a session: with 64 Track
// streams a batch holds several commits. Alone, a write is its own batch
// and waits for nobody.
#pragma once

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <vector>

namespace ralign::server {

class GroupCommit {
 public:
  // SQL the batch runs through `exec` (BEGIN IMMEDIATE, SAVEPOINT, ...), under
  // `lock`, the mutex that guards the connection.
  GroupCommit(std::mutex& lock, std::function<void(const char* sql)> exec)
      : lock_(lock), exec_(std::move(exec)) {}

  // Runs `work` in the next batch's transaction: returns what it returned
  // once the batch committed; rethrows what it threw (its writes undone),
  // or the commit's error. `work` runs under the connection's lock and must
  // not open a transaction of its own.
  bool run(const std::function<bool()>& work);

 private:
  struct Write {
    const std::function<bool()>* work = nullptr;
    bool result = false;
    std::exception_ptr error;
    bool done = false;
  };
  void run_batch(std::vector<Write*>& batch);

  std::mutex& lock_;
  const std::function<void(const char*)> exec_;
  std::mutex queue_mutex_;  // guards the three below
  std::condition_variable done_;
  std::vector<Write*> queue_;
  bool running_ = false;
};

}  // namespace ralign::server
