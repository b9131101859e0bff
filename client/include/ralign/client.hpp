// ralign::Client — a solver's side of ralign-server.
//
// A solver opens a session on its mesh, then calls advance() once a time
// step (explicit coupling) or once an iteration of a time window (implicit
// coupling, advance(curves, window, iteration, converged)). Each call
// returns where every node goes, in the solver's own node numbering, as
// dense #V x 3 arrays: positions and displacement from the step's base, the
// mesh at the start of the step's window (see proto/ralign/v1/ralign.proto
// for the window rules). A step for a new window first commits the
// previous window, so base() changes during that call: with explicit
// coupling, base() after the call is the previous step's aligned result and
// the displacement is the increment from it. A converged step is committed
// at once: base() after it is its own positions.
//
// Transport: every step is one unary Align call, so each call has its own
// deadline and can be retried on its own. Replies carry the moved nodes'
// displacements and positions, so the client's positions are the server's
// to the bit (base + displacement can be off by a rounding). The mesh goes up and comes back
// in parts (CreateSessionStream, GetMeshStream), so a mesh of millions of
// nodes needs no large message. Every step tells the server which base
// (commit number) it expects, so a step never builds on a base the client
// does not know. When the connection is lost (UNAVAILABLE) the client
// recreates its channel and retries. When the server restarted, it finds
// its session restored from the server's state directory; if the server
// lost the open window's pending iteration (a crash loses at most that),
// the client sends that one iteration again, so the session reaches the
// state it had and the next steps give the same results. The client keeps
// only that iteration's request, never the history. When the server no
// longer knows the session at all (it ran without a state directory, or
// reaped the session), the client opens a new one on its copy of the
// reference mesh (ClientOptions::recreate_lost): the steps go on, aligned
// from the reference mesh, and the displacements stay consistent with the
// solver's own mesh.
//
// Scaled out (several replicas behind a proxy, docker/README.md): the
// client chooses its session's id, and sends it in the "x-ralign-session"
// header of every call of the session, CreateSession included, so that the
// proxy sends them all to one replica; options.server is the proxy's
// address. When that replica dies, the next replica takes the session over
// from the shared store and the steps go on; a converged step that was
// committed just before its answer was lost is answered from the
// committed state (recovered()).
//
// Not thread-safe: one Client a thread (Clients are cheap; sessions are
// independent).
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "ralign/curve_spec.hpp"
#include "ralign/errors.hpp"
#include "ralign/mesh.hpp"
#include "ralign/options.hpp"
#include "ralign/report.hpp"

namespace ralign {

// TLS to the server, as PEM text (read_credential_file reads a file).
struct TlsOptions {
  bool enabled = false;  // false: plaintext
  std::string ca_pem;    // roots the server's certificate must chain to; empty: the system's
  std::string cert_pem;  // the client's certificate chain, for servers that require one
  std::string key_pem;   // and its private key
};

struct ClientOptions {
  std::string server = "127.0.0.1:50051";
  TlsOptions tls;
  // Sent as "authorization: Bearer <token>" on every call when not empty.
  std::string token;
  // Deadline of every call: the solve of a step and any reconnects included.
  std::chrono::milliseconds deadline{std::chrono::seconds(120)};
  // How long a reconnect waits for the channel to come up.
  std::chrono::milliseconds connect_timeout{std::chrono::seconds(5)};
  // Reconnect attempts a call after UNAVAILABLE; the wait between attempts
  // starts at retry_backoff and doubles.
  int retries = 3;
  std::chrono::milliseconds retry_backoff{200};
  // Open a new session when the server has lost one altogether (NOT_FOUND);
  // off: such a call throws ClientError.
  bool recreate_lost = true;
  // Keepalive pings on a connection quiet this long, so that a dead server is
  // noticed during a long solver step (0: none; servers accept one every 10 s).
  std::chrono::milliseconds keepalive_time{std::chrono::seconds(30)};
  // Largest message sent or received: a step's reply with include_positions
  // holds 24 bytes a node; meshes go up and down in parts of 1 MiB.
  int max_message_mb = 256;
  // Solver options sent with CreateSession.
  AlignOptions align;
};

// A call failed for good. code is the grpc::StatusCode value.
struct ClientError : std::runtime_error {
  ClientError(int code, const std::string& message);
  int code;
  // The server could not be reached (UNAVAILABLE or DEADLINE_EXCEEDED).
  bool unreachable() const;
  // The server refused the input (INVALID_ARGUMENT, or RESOURCE_EXHAUSTED
  // for a mesh or message over its limits).
  bool bad_input() const;
};

struct SessionInfo {
  std::string id;
  int nodes = 0, triangles = 0;
  int inverted = 0;  // in the reference mesh
  int flipped = 0;   // triangles re-oriented by the server (arrays) or reader (files)
  double min_quality = 0, mean_quality = 0;
  std::vector<std::string> warnings;
};

// One step's answer. Arrays hold 3 numbers a node, in the solver's numbering.
struct Step {
  long window = 0;
  int iteration = 0;
  AlignStatus status = AlignStatus::Rejected;
  std::string message;            // why, when not Aligned
  std::vector<double> positions;  // where the nodes are (the base when Rejected)
  // positions - the step's base, the mesh at the start of its window (zeros
  // when Rejected); the base is base() after the call, unless the step was
  // committed (converged), when base() is the positions.
  std::vector<double> displacement;
  std::vector<int> moved;  // nodes with a nonzero displacement, ascending
  AlignReport report;      // the server's report (empty if refused before solving)
  // The server's base for the step: the window of the iteration it came
  // from (-1: the reference mesh) and its commit number; whether the step
  // was committed (converged), and the session's commit number after it.
  long base_window = -1;
  long base_commit = 0;
  bool committed = false;
  long commit = 0;

  bool aligned() const { return status == AlignStatus::Aligned; }
};

// GetMesh: the server's view of the session.
struct SessionMesh {
  std::vector<double> current;    // pending iteration of the open window, else committed
  std::vector<double> committed;  // start of the open window
  std::vector<double> reference;
  std::vector<int> triangles;
  std::optional<long> window;
  bool has_pending = false;
  bool window_closed = false;  // a converged iteration committed `window`
  long committed_window = -1;  // the window the committed state came from (-1: reference)
  long commit = 0;             // its commit number
};

enum class Health { Serving, NotServing, Unknown };

// grpc.health.v1 Check of `service` ("" = the whole server). Throws
// ClientError when the server cannot be reached.
Health check_health(const std::string& server, std::chrono::milliseconds deadline,
                    const std::string& service = "");
// The same over options.server, options.tls and options.token, within options.deadline.
Health check_health(const ClientOptions& options, const std::string& service = "");

// The whole file (a PEM certificate or key, a token file). Throws ClientError
// (INVALID_ARGUMENT) naming the file when it cannot be read.
std::string read_credential_file(const std::string& path);
// TLS options from PEM files: ca may be empty (the system's roots); cert and
// key go together. Throws ClientError as read_credential_file does, and when
// only one of cert and key is given.
TlsOptions tls_from_files(const std::string& ca, const std::string& cert, const std::string& key);
// The bearer token: the first non-blank line of token_file when it is given
// (ClientError when it cannot be read or holds none), else $RALIGN_TOKEN,
// else "" (no token).
std::string bearer_token(const std::string& token_file = "");

class Client {
 public:
  explicit Client(ClientOptions options = {});
  ~Client();
  Client(Client&&) noexcept;
  Client& operator=(Client&&) noexcept;

  // Opens a session on the solver's arrays: xyz 3 per node, triangles 3 node
  // indices per triangle (0-based). Throws ClientError (INVALID_ARGUMENT for
  // a mesh the server refuses, RESOURCE_EXHAUSTED for server limits).
  SessionInfo open(std::vector<double> xyz, std::vector<int> triangles);
  SessionInfo open(const Mesh& mesh);
  // Reads the mesh with ralign::io (InputError for a bad file) and opens it.
  SessionInfo open_file(const std::string& path);
  // Takes over a session that exists on the server (a solver restarted from
  // its checkpoint, with the id it saved), closing the one this client had:
  // its mesh, window and base come from the server. Throws ClientError
  // (NOT_FOUND for an unknown session).
  void attach(const std::string& session_id);

  // Explicit coupling: each call is a new window (the previous one + 1,
  // starting at 0), iteration 0.
  Step advance(const std::vector<CurveSpec>& curves);
  // Implicit coupling: every iteration of a window starts from base(); a
  // greater window first commits the last aligned iteration of the previous
  // one; a converged iteration is committed at once, aligned or incomplete,
  // and the window takes no more. Curves the server refuses (malformed,
  // leaving the mesh, a lower or closed window) give a Rejected step, the
  // session unchanged. Throws ClientError for anything else.
  Step advance(const std::vector<CurveSpec>& curves, long window, int iteration,
               bool converged = false);

  // The server's view (GetMesh).
  SessionMesh current_mesh();
  // Back to the reference mesh (ResetSession); forgets the history.
  void reset();
  // Closes the session (CloseSession). The destructor does it too, quietly.
  void close();
  // Forgets the session without closing it: it stays on the server, for a
  // later attach().
  void detach();

  const std::string& session_id() const;
  // The mesh at the start of the open window (3 per node).
  const std::vector<double>& base() const;
  const std::vector<double>& reference() const;
  const std::vector<int>& triangles() const;
  std::optional<long> window() const;

  void set_deadline(std::chrono::milliseconds deadline);
  // How often the channel was recreated; a pending iteration the server had
  // lost was sent again; a session the server had lost was opened anew.
  int reconnects() const;
  int resends() const;
  int recreations() const;
  // A converged step whose answer was lost with its connection (a replica
  // killed after it committed) was answered from the server's committed
  // state, its report empty.
  int recovered() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ralign
