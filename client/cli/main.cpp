// ralign-client: drives ralign-server from the command line.
//
//   ralign-client track --server 127.0.0.1:50051 --mesh grid.msh
//                       --frames pitching.jsonl [--out-dir out] [--report report.json]
//   ralign-client health --server 127.0.0.1:50051
//
// Both take --tls-ca CA.pem (TLS; --tls alone trusts the system's roots),
// --tls-cert/--tls-key for servers that require a client certificate, and
// --token-file (default: $RALIGN_TOKEN) for servers that require a bearer token.
//
// track streams one curve document a line (explicit coupling: frame k is
// window k, each step the converged iteration of its window, so it is
// committed at once), applies each step's displacements to its own copy of
// the mesh and writes it as out/step_NNNN.vtu, in the input's node order (no
// files without --out-dir: a long run may want the report alone).
// It prints "session ID" first. --session ID goes on with a session that
// exists (after a restart of the client or of the server), from the server's
// committed mesh; --from K and --to K run frames K.. K only; --keep-session
// leaves the session open at the end.
//
// Exit codes: 0 every step aligned (health: SERVING), 1 some step not
// aligned (health: not serving) or the server failed, 2 bad input or usage,
// 3 server unreachable.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "ralign/client.hpp"
#include "ralign/io/curve_json.hpp"
#include "ralign/io/mesh_io.hpp"

namespace {

enum Exit { kAligned = 0, kNotAligned = 1, kBadInput = 2, kUnreachable = 3 };

// TLS and token options, the same for every subcommand.
struct Transport {
  bool tls = false;
  std::string ca, cert, key, token_file;

  void add_to(CLI::App* cmd) {
    cmd->add_flag("--tls", tls, "TLS, trusting the system's roots unless --tls-ca");
    cmd->add_option("--tls-ca", ca, "PEM CA bundle the server's certificate chains to (TLS)")
        ->check(CLI::ExistingFile);
    cmd->add_option("--tls-cert", cert, "PEM client certificate, for servers that require one")
        ->check(CLI::ExistingFile);
    cmd->add_option("--tls-key", key, "PEM private key of --tls-cert")->check(CLI::ExistingFile);
    cmd->add_option(
           "--token-file", token_file,
           "bearer token (first line), for servers that require one; default $RALIGN_TOKEN")
        ->check(CLI::ExistingFile);
  }
  // Throws ClientError for unreadable files or a certificate without its key.
  void apply(ralign::ClientOptions& o) const {
    if (tls || !ca.empty() || !cert.empty() || !key.empty()) {
      o.tls = ralign::tls_from_files(ca, cert, key);
    }
    o.token = ralign::bearer_token(token_file);
  }
};

struct TrackArgs {
  Transport transport;
  std::string server = "127.0.0.1:50051";
  std::string mesh, frames, out_dir, report;
  std::string session;  // go on with this session
  long first = 0, last = -1;
  bool keep_session = false;
  long deadline_ms = 120000;
};

struct HealthArgs {
  Transport transport;
  std::string server = "127.0.0.1:50051";
  std::string service;
  long deadline_ms = 5000;
};

int exit_for(const ralign::ClientError& e) {
  std::cerr << "ralign-client: " << e.what() << "\n";
  if (e.unreachable()) return kUnreachable;
  if (e.bad_input()) return kBadInput;
  return kNotAligned;
}

const char* status_name(ralign::AlignStatus s) {
  switch (s) {
    case ralign::AlignStatus::Aligned:
      return "aligned";
    case ralign::AlignStatus::Incomplete:
      return "incomplete";
    default:
      return "rejected";
  }
}

nlohmann::json quality_json(const ralign::QualitySummary& q) {
  return {{"count", q.count},
          {"inverted", q.inverted},
          {"min", q.min},
          {"mean", q.mean},
          {"max", q.max}};
}

nlohmann::json step_json(std::size_t index, const ralign::CurveDocument& frame,
                         const ralign::Step& s) {
  const ralign::AlignReport& r = s.report;
  nlohmann::json curves = nlohmann::json::array();
  for (const ralign::CurveReport& c : r.curves) {
    nlohmann::json gaps = nlohmann::json::array();
    for (const ralign::CurveGap& g : c.gaps) {
      gaps.push_back({{"from_node", g.from_node},
                      {"to_node", g.to_node},
                      {"arc_from", g.arc_from},
                      {"arc_to", g.arc_to}});
    }
    curves.push_back({{"id", c.id},
                      {"length", c.length},
                      {"coverage", c.coverage},
                      {"nodes_on_curve", c.nodes_on_curve},
                      {"pinned_met", c.pinned_met},
                      {"pinned_total", c.pinned_total},
                      {"gaps", gaps}});
  }
  nlohmann::json warnings = nlohmann::json::array();
  for (const ralign::QualityWarning& w : r.warnings)
    warnings.push_back({{"triangle", w.triangle}, {"quality", w.quality}, {"why", w.why}});
  return {{"index", index},
          {"step", frame.step},
          {"time", frame.time},
          {"window", s.window},
          {"status", status_name(s.status)},
          {"message", s.message},
          {"nodes_moved", s.moved.size()},
          {"iterations", r.iterations},
          {"forced_projections", r.forced_projections},
          {"extractions", r.extractions},
          {"meetings", r.meetings},
          {"snaps", r.snaps.size()},
          {"warnings", warnings},
          {"warm_start", r.warm_start},
          {"fell_back_to_cold", r.fell_back_to_cold},
          {"relaxed_epsilon", r.relaxed_epsilon},
          {"compute_seconds", r.seconds},
          {"quality_before", quality_json(r.quality_before)},
          {"quality_after", quality_json(r.quality_after)},
          {"curves", curves}};
}

void write_report(const TrackArgs& a, const nlohmann::json& steps) {
  if (a.report.empty()) return;
  int counts[3] = {0, 0, 0};
  for (const auto& s : steps) {
    const std::string st = s["status"];
    ++counts[st == "aligned" ? 0 : st == "incomplete" ? 1 : 2];
  }
  const nlohmann::json doc = {{"server", a.server},      {"mesh", a.mesh},
                              {"frames", a.frames},      {"aligned", counts[0]},
                              {"incomplete", counts[1]}, {"rejected", counts[2]},
                              {"steps", steps}};
  std::ofstream out(a.report);
  out << doc.dump(2) << "\n";
  if (!out) std::cerr << "ralign-client: cannot write " << a.report << "\n";
}

int track(const TrackArgs& a) {
  ralign::io::ReadResult read;
  std::vector<ralign::CurveDocument> frames;
  try {
    read = ralign::io::read_mesh(a.mesh);
    frames = ralign::io::read_curve_stream(a.frames);
    if (!a.out_dir.empty()) std::filesystem::create_directories(a.out_dir);
  } catch (const std::exception& e) {
    std::cerr << "ralign-client: " << e.what() << "\n";
    return kBadInput;
  }
  if (frames.empty()) {
    std::cerr << "ralign-client: " << a.frames << " holds no frame\n";
    return kBadInput;
  }

  ralign::ClientOptions options;
  options.server = a.server;
  options.deadline = std::chrono::milliseconds(a.deadline_ms);
  try {
    a.transport.apply(options);
  } catch (const ralign::ClientError& e) {
    return exit_for(e);
  }
  ralign::Client client(options);
  try {
    if (a.session.empty()) {
      client.open(read.mesh);
    } else {
      client.attach(a.session);
    }
  } catch (const ralign::ClientError& e) {
    return exit_for(e);
  }
  std::cout << "session " << client.session_id() << std::endl;
  struct KeepSession {  // however track ends, before the client closes the session
    ralign::Client& client;
    bool on;
    ~KeepSession() {
      if (on) client.detach();
    }
  } keep{client, a.keep_session};

  ralign::Mesh own = read.mesh;  // our copy, moved by the server's displacements
  if (client.base().size() != 3 * own.nodes.size()) {
    std::cerr << "ralign-client: session " << client.session_id() << " has "
              << client.base().size() / 3 << " nodes, " << a.mesh << " " << own.nodes.size()
              << "\n";
    return kBadInput;
  }
  for (std::size_t i = 0; i < own.nodes.size(); ++i) {
    own.nodes[i] =
        ralign::Vec3(client.base()[3 * i], client.base()[3 * i + 1], client.base()[3 * i + 2]);
  }
  std::vector<ralign::Vec3> base = own.nodes;
  nlohmann::json steps = nlohmann::json::array();
  bool all_aligned = true;
  const std::size_t end =
      a.last < 0 ? frames.size() : std::min(frames.size(), static_cast<std::size_t>(a.last) + 1);
  for (std::size_t k = static_cast<std::size_t>(a.first); k < end; ++k) {
    ralign::Step s;
    try {
      s = client.advance(frames[k].curves, static_cast<long>(k), 0, true);
    } catch (const ralign::ClientError& e) {
      write_report(a, steps);
      return exit_for(e);
    }
    for (std::size_t i = 0; i < own.nodes.size(); ++i) {
      const double* d = &s.displacement[3 * i];
      own.nodes[i] = base[i] + ralign::Vec3(d[0], d[1], d[2]);
    }
    char name[32];
    std::snprintf(name, sizeof name, "step_%04zu.vtu", k);
    try {
      if (!a.out_dir.empty())
        ralign::io::write_mesh((std::filesystem::path(a.out_dir) / name).string(), own);
    } catch (const std::exception& e) {
      std::cerr << "ralign-client: " << e.what() << "\n";
      return kBadInput;
    }
    // The next window starts at the committed positions themselves: base +
    // displacement can be off by a rounding, which would add up over the
    // windows (and a run resumed from the server's committed mesh would not
    // write the same files).
    if (s.committed) {
      for (std::size_t i = 0; i < base.size(); ++i) {
        base[i] = ralign::Vec3(s.positions[3 * i], s.positions[3 * i + 1], s.positions[3 * i + 2]);
      }
    }
    all_aligned = all_aligned && s.aligned();
    steps.push_back(step_json(k, frames[k], s));
    std::cout << name << ": " << status_name(s.status) << ", " << s.moved.size()
              << " nodes moved, min quality " << s.report.quality_after.min
              << (s.message.empty() ? "" : " (" + s.message + ")") << std::endl;
  }
  write_report(a, steps);
  return all_aligned ? kAligned : kNotAligned;
}

int health(const HealthArgs& a) {
  try {
    ralign::ClientOptions options;
    options.server = a.server;
    options.deadline = std::chrono::milliseconds(a.deadline_ms);
    a.transport.apply(options);
    const ralign::Health h = ralign::check_health(options, a.service);
    const char* names[] = {"SERVING", "NOT_SERVING", "UNKNOWN"};
    std::cout << names[static_cast<int>(h)] << std::endl;
    return h == ralign::Health::Serving ? kAligned : kNotAligned;
  } catch (const ralign::ClientError& e) {
    return exit_for(e);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ralign-client: drive ralign-server (moving-mesh alignment)"};
  app.require_subcommand(1);

  TrackArgs t;
  CLI::App* track_cmd = app.add_subcommand("track", "stream a .jsonl of curve documents");
  track_cmd->add_option("--server", t.server, "server address")->capture_default_str();
  track_cmd->add_option("--mesh", t.mesh, "reference mesh (.msh .vtk .vtu .obj .off)")->required();
  track_cmd->add_option("--frames", t.frames, "curve documents, one a line")->required();
  track_cmd->add_option("--out-dir", t.out_dir, "where step_NNNN.vtu go (none without it)");
  track_cmd->add_option("--report", t.report, "per-step reports as JSON");
  track_cmd->add_option("--session", t.session,
                        "go on with this session (from its committed mesh) instead of opening one");
  track_cmd->add_option("--from", t.first, "first frame to send (its index is its window)")
      ->check(CLI::NonNegativeNumber);
  track_cmd->add_option("--to", t.last, "last frame to send (default: the last one)")
      ->check(CLI::NonNegativeNumber);
  track_cmd->add_flag("--keep-session", t.keep_session, "leave the session open at the end");
  track_cmd->add_option("--deadline-ms", t.deadline_ms, "deadline of every call")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  t.transport.add_to(track_cmd);

  HealthArgs h;
  CLI::App* health_cmd = app.add_subcommand("health", "grpc.health.v1 check; 0 when SERVING");
  health_cmd->add_option("--server", h.server, "server address")->capture_default_str();
  health_cmd->add_option("--service", h.service, "service name (default: the whole server)");
  health_cmd->add_option("--deadline-ms", h.deadline_ms, "deadline of the check")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  h.transport.add_to(health_cmd);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kBadInput;
  }
  if (*track_cmd) return track(t);
  return health(h);
}
