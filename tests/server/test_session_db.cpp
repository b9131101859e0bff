// The session database (server/session_db.hpp) on a real SQLite file: what
// is written is read back, across reopening, and one server a directory.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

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
  EXPECT_EQ(sqlite3_exec(raw, "UPDATE sessions SET mesh = x'00' WHERE id = 'bad'", nullptr, nullptr,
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

}  // namespace
}  // namespace ralign::server
