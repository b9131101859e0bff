// Writes of many sessions at once, as many Track streams make them: SQLite's
// group commit (server/group_commit.hpp) and PostgreSQL's fenced writes
// from many threads leave every session's last marks stored, and a write
// that fails fails alone. In tests/service so that the ThreadSanitizer
// stage runs it.
#include <thread>

#include "pg_store.hpp"
#include "postgres.hpp"
#include "session_db.hpp"

namespace ralign::test {
namespace {

using server::StateStore;
using server::WindowState;

constexpr int kThreads = 8, kWrites = 40;

std::string id_of(int t) {
  char id[33];
  std::snprintf(id, sizeof id, "%032x", t + 1);
  return id;
}

// kThreads sessions, each written kWrites times from its own thread.
void write_concurrently(StateStore& store) {
  for (int t = 0; t < kThreads; ++t) store.insert(id_of(t), "", grid_mesh(3), AlignOptions{}, {});
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&store, t] {
      for (int k = 1; k <= kWrites; ++k) {
        WindowState m;
        m.window = k;
        m.commit = k;
        m.committed_window = k - 1;
        if (k % 2) {
          store.save_window(id_of(t), m);
        } else {
          store.save_commit(id_of(t), m, nullptr);
        }
      }
    });
  }
  for (auto& th : threads) th.join();
}

TEST(GroupCommitTest, EverySessionsLastWriteIsStored) {
  TempDir dir;
  {
    server::SessionDb db(dir.path());
    write_concurrently(db);
    // A write for a closed session changes nothing and fails nobody else.
    db.remove(id_of(0));
    WindowState m;
    m.window = 99;
    db.save_window(id_of(0), m);
  }
  server::SessionDb db(dir.path());
  int seen = 0;
  db.for_each(
      [&](server::StoredSession&& s) {
        ++seen;
        EXPECT_NE(s.id, id_of(0));
        EXPECT_EQ(s.marks.window.value_or(-1), kWrites) << s.id;
        EXPECT_EQ(s.marks.commit, kWrites) << s.id;
      },
      [](const std::string& id, const std::string& why) { ADD_FAILURE() << id << ": " << why; });
  EXPECT_EQ(seen, kThreads - 1);
}

TEST(GroupCommitTest, PostgresWritesFromManyThreads) {
  if (postgres_bin_dir().empty()) GTEST_SKIP() << "PostgreSQL is not installed (postgresql)";
  PostgresCluster pg;
  server::PgStore store(pg.url(), "replica-a");
  write_concurrently(store);
  EXPECT_EQ(pg.sql("SELECT count(*) FROM ralign_sessions WHERE window_number = " +
                   std::to_string(kWrites) + " AND commit_number = " + std::to_string(kWrites)),
            std::to_string(kThreads) + "\n");
}

}  // namespace
}  // namespace ralign::test
