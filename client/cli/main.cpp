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
#include <optional>
#include <string>

#include "alignment_flags.hpp"
#include "json_stream.hpp"
#include "ralign/client.hpp"
#include "ralign/io/curve_json.hpp"
#include "ralign/io/mesh_io.hpp"
#include "report_json.hpp"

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
  ralign::AlignOptions align;  // the new session's (an attached one keeps its own)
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

// A step's entry in the report: the core's report of its solve
// (report_json, as `ralign track` writes it), with the frame, the window
// and what the server made of the step.
nlohmann::json step_json(std::size_t index, const ralign::CurveDocument& frame,
                         const ralign::Step& s) {
  nlohmann::json j = ralign::cli::report_json(s.report);
  j["index"] = index;
  j["step"] = frame.step;
  j["time"] = frame.time;
  j["window"] = s.window;
  j["status"] = status_name(s.status);
  j["message"] = s.message;
  j["nodes_moved"] = s.moved.size();
  return j;
}

// The report file, written as the steps come (nothing kept in memory) and
// closed with the counts however track ends.
class TrackReport {
 public:
  explicit TrackReport(const TrackArgs& a) {
    if (a.report.empty()) return;
    stream_.emplace(a.report,
                    nlohmann::json{{"server", a.server},
                                   {"mesh", a.mesh},
                                   {"frames", a.frames},
                                   {"options", ralign::cli::options_json(a.align)}},
                    "steps");
  }
  ~TrackReport() {
    try {
      if (stream_)
        stream_->finish(
            {{"aligned", counts_[0]}, {"incomplete", counts_[1]}, {"rejected", counts_[2]}});
    } catch (const std::exception& e) {
      std::cerr << "ralign-client: " << e.what() << "\n";
    }
  }
  void add(std::size_t index, const ralign::CurveDocument& frame, const ralign::Step& s) {
    ++counts_[s.status == ralign::AlignStatus::Aligned      ? 0
              : s.status == ralign::AlignStatus::Incomplete ? 1
                                                            : 2];
    if (stream_) stream_->append(step_json(index, frame, s));
  }

 private:
  std::optional<ralign::cli::JsonStream> stream_;
  int counts_[3] = {0, 0, 0};
};

int track(const TrackArgs& a) {
  ralign::io::ReadResult read;
  std::vector<ralign::CurveDocument> frames;
  try {
    ralign::validate(a.align);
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
  std::optional<TrackReport> report;  // opened first: a path that cannot be written fails at once
  try {
    report.emplace(a);
  } catch (const std::exception& e) {
    std::cerr << "ralign-client: " << e.what() << "\n";
    return kBadInput;
  }

  ralign::ClientOptions options;
  options.server = a.server;
  options.deadline = std::chrono::milliseconds(a.deadline_ms);
  options.align = a.align;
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
  bool all_aligned = true;
  const std::size_t end =
      a.last < 0 ? frames.size() : std::min(frames.size(), static_cast<std::size_t>(a.last) + 1);
  for (std::size_t k = static_cast<std::size_t>(a.first); k < end; ++k) {
    ralign::Step s;
    try {
      s = client.advance(frames[k].curves, static_cast<long>(k), 0, true);
    } catch (const ralign::ClientError& e) {
      return exit_for(e);  // the report closes with the steps so far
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
    report->add(k, frames[k], s);
    std::cout << name << ": " << status_name(s.status) << ", " << s.moved.size()
              << " nodes moved, min quality " << s.report.quality_after.min
              << (s.message.empty() ? "" : " (" + s.message + ")") << std::endl;
  }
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
  ralign::cli::add_alignment_options(track_cmd, t.align);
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
