// The session database (server/session_db.hpp) on a real SQLite file: what
// is written is read back, across reopening, and one server a directory.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <vector>

#include "ralign/aligner.hpp"
#include "ralign/demo_cases.hpp"
#include "session_db.hpp"
#include "state_codec.hpp"

namespace ralign::server {
namespace {

class SessionDbTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "ralign-db-test-XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern + "/state";  // created by the database
  }
  void TearDown() override {
    std::filesystem::remove_all(std::filesystem::path(dir_).parent_path());
  }

  std::vector<StoredSession> read_all(SessionDb& db) {
    std::vector<StoredSession> out;
    db.for_each(
        [&](StoredSession&& s) { out.push_back(std::move(s)); },
        [](const std::string& id, const std::string& why) { ADD_FAILURE() << id << ": " << why; });
    return out;
  }

  std::string dir_;
};

TEST_F(SessionDbTest, WhatIsWrittenIsReadBackAfterReopening) {
  Aligner al(triangulated_grid(10, 10, 0, 1, 0, 1));
  CurveSpec c;
  c.id = "line";
  c.points = {Vec2(0.2, 0.45), Vec2(0.8, 0.55)};
  ASSERT_EQ(al.align({c}).status, AlignStatus::Aligned);
  AlignOptions options;
  options.epsilon = 0.25;
  WindowState marks;
  marks.window = 7;
  marks.closed = true;
  marks.committed_window = 7;
  marks.commit = 3;
  {
    SessionDb db(dir_);
    db.insert("a", "owner-a", al.reference(), options, {});
    db.insert("b", "", al.reference(), {}, {});
    db.save_commit("a", marks, &al.state());
    WindowState b;
    b.window = 2;
    db.save_window("b", b);
    EXPECT_EQ(db.count(), 2);
  }
  SessionDb db(dir_);
  const std::vector<StoredSession> back = read_all(db);
  ASSERT_EQ(back.size(), 2u);
  const StoredSession& a = back[0];
  EXPECT_EQ(a.id, "a");
  EXPECT_EQ(a.owner, "owner-a");
  EXPECT_EQ(a.reference.nodes, al.reference().nodes);
  EXPECT_EQ(a.reference.triangles, al.reference().triangles);
  EXPECT_EQ(a.options.epsilon, 0.25);
  EXPECT_EQ(a.marks.window, 7);
  EXPECT_TRUE(a.marks.closed);
  EXPECT_EQ(a.marks.committed_window, 7);
  EXPECT_EQ(a.marks.commit, 3);
  ASSERT_TRUE(a.committed.has_value());
  EXPECT_EQ(encode_state(*a.committed), encode_state(al.state()));
  const StoredSession& b = back[1];
  EXPECT_EQ(b.id, "b");
  EXPECT_EQ(b.marks.window, 2);
  EXPECT_FALSE(b.marks.closed);
  EXPECT_EQ(b.marks.committed_window, -1);
  EXPECT_FALSE(b.committed.has_value());  // still the reference state

  // A reset stores the reference state again; a close deletes the row.
  db.save_commit("a", WindowState{std::nullopt, false, -1, 4}, nullptr);
  db.remove("b");
  const std::vector<StoredSession> after = read_all(db);
  ASSERT_EQ(after.size(), 1u);
  EXPECT_FALSE(after[0].committed.has_value());
  EXPECT_FALSE(after[0].marks.window.has_value());
  EXPECT_EQ(after[0].marks.commit, 4);
}

TEST_F(SessionDbTest, OneServerADirectory) {
  SessionDb first(dir_);
  try {
    SessionDb second(dir_);
    FAIL() << "two databases on one directory";
  } catch (const StorageError& e) {
    EXPECT_NE(std::string(e.what()).find("in use by another ralign-server"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(std::filesystem::status(dir_).permissions() & std::filesystem::perms::all,
            std::filesystem::perms::owner_all);
}

TEST_F(SessionDbTest, AnUnreadableRowIsSkippedAndKept) {
  {
    SessionDb db(dir_);
    db.insert("good", "", triangulated_grid(3, 3, 0, 1, 0, 1), {}, {});
    db.insert("bad", "", triangulated_grid(3, 3, 0, 1, 0, 1), {}, {});
  }
  // Damage one row's mesh behind the database's back.
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open((dir_ + "/sessions.sqlite3").c_str(), &raw), SQLITE_OK);
  EXPECT_EQ(sqlite3_exec(raw, "UPDATE meshes SET mesh = x'00' WHERE id = 'bad'", nullptr, nullptr,
                         nullptr),
            SQLITE_OK);
  sqlite3_close(raw);
  SessionDb db(dir_);
  std::vector<std::string> restored, skipped;
  db.for_each([&](StoredSession&& s) { restored.push_back(s.id); },
              [&](const std::string& id, const std::string&) { skipped.push_back(id); });
  EXPECT_EQ(restored, std::vector<std::string>{"good"});
  EXPECT_EQ(skipped, std::vector<std::string>{"bad"});
  EXPECT_EQ(db.count(), 2);
}

// Rows of a table, behind the database's back.
long rows(const std::string& file, const std::string& sql) {
  sqlite3* raw = nullptr;
  EXPECT_EQ(sqlite3_open(file.c_str(), &raw), SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(raw, sql.c_str(), -1, &st, nullptr), SQLITE_OK) << sql;
  const long n = sqlite3_step(st) == SQLITE_ROW ? sqlite3_column_int64(st, 0) : -1;
  sqlite3_finalize(st);
  sqlite3_close(raw);
  return n;
}

CurveSpec circle_at(double x) {
  CurveSpec c;
  c.id = "circle";
  c.closed = true;
  for (int k = 0; k < 24; ++k)
    c.points.emplace_back(x + 0.15 * std::cos(2 * M_PI * k / 24),
                          0.5 + 0.15 * std::sin(2 * M_PI * k / 24));
  return c;
}

// A stream of small steps: each commit after the first is stored as the
// change from the one before, and the last state comes back bit for bit;
// once the changes add up to half a state, the next commit is whole again.
TEST_F(SessionDbTest, CommitsAreStoredAsChangesAndReadBackBitForBit) {
  Aligner al(triangulated_grid(40, 40, 0, 1, 0, 1));
  const std::string file = dir_ + "/sessions.sqlite3";
  std::vector<long> changes;
  {
    SessionDb db(dir_);
    db.insert("s", "", al.reference(), {}, {});
    AlignmentState stored = al.state();  // the reference: stored as no row
    for (int step = 0; step < 12; ++step) {
      ASSERT_EQ(al.advance({circle_at(0.4 + 0.004 * step)}).status, AlignStatus::Aligned);
      const StateChange change = change_between(stored, al.state());
      db.save_commit(
          "s", WindowState{step, false, step, step + 1}, &al.state(),
          step == 0 ? std::vector<const StateChange*>{} : std::vector<const StateChange*>{&change},
          step);
      stored = al.state();
      changes.push_back(rows(file, "SELECT count(*) FROM state_changes"));
    }
  }
  EXPECT_EQ(changes[0], 0);  // the first commit over the reference: whole
  EXPECT_EQ(changes[1], 1);
  EXPECT_EQ(changes[2], 2);
  // Whole again at some point, and changes after it.
  bool whole_again = false;
  for (std::size_t k = 2; k < changes.size(); ++k) whole_again |= changes[k] < changes[k - 1];
  EXPECT_TRUE(whole_again) << "no compaction in " << changes.size() << " commits";
  SessionDb db(dir_);
  const std::vector<StoredSession> back = read_all(db);
  ASSERT_EQ(back.size(), 1u);
  ASSERT_TRUE(back[0].committed.has_value());
  EXPECT_EQ(encode_state(*back[0].committed), encode_state(al.state()));
  EXPECT_EQ(back[0].marks.commit, 12);

  // Restored, the next commit is a change over what was read back.
  ASSERT_EQ(al.advance({circle_at(0.5)}).status, AlignStatus::Aligned);
  const long before = rows(file, "SELECT count(*) FROM state_changes");
  const StateChange over_restored = change_between(*back[0].committed, al.state());
  db.save_commit("s", WindowState{12, false, 12, 13}, &al.state(), {&over_restored}, 12);
  EXPECT_EQ(rows(file, "SELECT count(*) FROM state_changes"), before + 1);
  // A caller whose base is not the database's last commit gets C stored whole.
  const AlignmentState moved = al.state();
  ASSERT_EQ(al.advance({circle_at(0.52)}).status, AlignStatus::Aligned);
  const StateChange over_moved = change_between(moved, al.state());
  db.save_commit("s", WindowState{13, false, 13, 14}, &al.state(), {&over_moved}, 12);
  EXPECT_EQ(rows(file, "SELECT count(*) FROM state_changes"), 0);
  EXPECT_EQ(encode_state(*read_all(db)[0].committed), encode_state(al.state()));
  // A reset drops the state and its changes.
  db.save_commit("s", WindowState{std::nullopt, false, -1, 14}, nullptr);
  EXPECT_EQ(rows(file, "SELECT count(*) FROM state_changes"), 0);
  EXPECT_EQ(rows(file, "SELECT count(*) FROM states"), 0);
  const std::vector<StoredSession> reset = read_all(db);
  ASSERT_EQ(reset.size(), 1u);
  EXPECT_FALSE(reset[0].committed.has_value());
  // A close deletes every row of the session.
  db.remove("s");
  for (const char* table : {"sessions", "meshes", "states", "state_changes"})
    EXPECT_EQ(rows(file, std::string("SELECT count(*) FROM ") + table), 0) << table;
}

// A database of version 1 (the mesh and the state in the sessions row) is
// read, and upgraded in place to version 2.
TEST_F(SessionDbTest, AVersion1DatabaseIsUpgradedInPlace) {
  Aligner al(triangulated_grid(10, 10, 0, 1, 0, 1));
  ASSERT_EQ(al.align({circle_at(0.5)}).status, AlignStatus::Aligned);
  std::filesystem::create_directories(dir_);
  const std::string file = dir_ + "/sessions.sqlite3";
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &raw), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(raw,
                         "CREATE TABLE sessions (id TEXT PRIMARY KEY, owner TEXT NOT NULL, "
                         "created_unix REAL NOT NULL, mesh BLOB NOT NULL, options BLOB NOT NULL, "
                         "window INTEGER, window_closed INTEGER NOT NULL, committed_window "
                         "INTEGER NOT NULL, commit_number INTEGER NOT NULL, state BLOB); "
                         "PRAGMA user_version = 1;",
                         nullptr, nullptr, nullptr),
            SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  ASSERT_EQ(
      sqlite3_prepare_v2(raw, "INSERT INTO sessions VALUES (?1, 'o', 1.0, ?2, ?3, 5, 1, 5, 2, ?4)",
                         -1, &st, nullptr),
      SQLITE_OK);
  const std::string mesh = encode_mesh(al.reference()), options = encode_options({}),
                    state = encode_state(al.state());
  int i = 1;
  for (const std::string* b : {&mesh, &options, &state}) {
    if (b == &mesh) sqlite3_bind_text(st, i++, "old", -1, SQLITE_STATIC);
    sqlite3_bind_blob64(st, i++, b->data(), b->size(), SQLITE_STATIC);
  }
  ASSERT_EQ(sqlite3_step(st), SQLITE_DONE);
  sqlite3_finalize(st);
  sqlite3_close(raw);

  SessionDb db(dir_);
  const std::vector<StoredSession> back = read_all(db);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].id, "old");
  EXPECT_EQ(back[0].marks.window, 5);
  EXPECT_EQ(back[0].marks.commit, 2);
  EXPECT_EQ(back[0].reference.nodes, al.reference().nodes);
  ASSERT_TRUE(back[0].committed.has_value());
  EXPECT_EQ(encode_state(*back[0].committed), state);
  EXPECT_EQ(rows(file, "PRAGMA user_version"), 2);
  EXPECT_EQ(rows(file,
                 "SELECT count(*) FROM pragma_table_info('sessions') WHERE name IN "
                 "('mesh', 'state')"),
            0);
}

}  // namespace
}  // namespace ralign::server
