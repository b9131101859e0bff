#include "group_commit.hpp"

namespace ralign::server {

bool GroupCommit::run(const std::function<bool()>& work) {
  Write me;
  me.work = &work;
  std::unique_lock q(queue_mutex_);
  queue_.push_back(&me);
  while (!me.done) {
    if (running_) {
      done_.wait(q);
      continue;
    }
    running_ = true;  // this writer leads the next batch
    std::vector<Write*> batch;
    batch.swap(queue_);
    q.unlock();
    run_batch(batch);
    q.lock();
    running_ = false;
    for (Write* w : batch) w->done = true;
    done_.notify_all();
  }
  if (me.error) std::rethrow_exception(me.error);
  return me.result;
}

void GroupCommit::run_batch(std::vector<Write*>& batch) {
  std::lock_guard connection(lock_);
  try {
    exec_("BEGIN IMMEDIATE");
  } catch (...) {
    for (Write* w : batch) w->error = std::current_exception();
    return;
  }
  for (Write* w : batch) {
    try {
      exec_("SAVEPOINT one_write");
      w->result = (*w->work)();
      exec_("RELEASE one_write");
    } catch (...) {
      w->error = std::current_exception();
      try {
        exec_("ROLLBACK TO one_write");
        exec_("RELEASE one_write");
      } catch (...) {
        // The COMMIT below fails too, and says why.
      }
    }
  }
  try {
    exec_("COMMIT");
  } catch (...) {
    const std::exception_ptr e = std::current_exception();
    try {
      exec_("ROLLBACK");
    } catch (...) {
    }
    for (Write* w : batch) w->error = e;
  }
}

}  // namespace ralign::server
