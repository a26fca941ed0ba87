// SPDX-License-Identifier: Apache-2.0
// A GDB remote-serial-protocol stub for the RV32 instruction-set simulator,
// on 127.0.0.1 (vp run --gdb PORT), enough for Debian's gdb-multiarch:
// registers (g, G, p, P; x0-x31 and pc, with a target description),
// memory (m, M, X; the register bank through debug transport, without side
// effects), software breakpoints (Z0/z0, Z1/z1 alike), step (s), continue
// (c), ?, qSupported, qXfer:features:read, detach (D: the run goes on to
// its end) and kill (k: the run stops). There is no Debian package of a
// stub library, so this is a small one. It serves GDB on the CPU's thread
// while the core is stopped, so simulated time stands still meanwhile.
#pragma once

#include <string>

#include "gfx/cpu/debugger.h"

namespace gfx::cpu {

class GdbStub : public Debugger {
 public:
  // Listens on 127.0.0.1:port (0: a free port, see port()). Throws
  // std::runtime_error with the reason if it cannot.
  explicit GdbStub(int port);
  ~GdbStub() override;
  GdbStub(const GdbStub&) = delete;
  GdbStub& operator=(const GdbStub&) = delete;

  int port() const { return port_; }

  // The first stop waits for GDB to connect.
  Resume stopped(DebugTarget& target, int signal) override;
  void ended(int exit_code, int signal) override;

 private:
  bool connect();
  std::string read_packet();  // the payload; "" when GDB has gone
  void send(const std::string& payload);
  // One command; sets `resume` when it lets the core run.
  std::string handle(const std::string& packet, DebugTarget& target, Resume*& resume, Resume& storage);

  int listen_fd_ = -1;
  int fd_ = -1;
  int port_ = 0;
  int signal_ = 5;
  bool first_stop_ = true;  // GDB asks with ?; later stops answer its c or s
  bool gone_ = false;  // GDB closed the connection: treated as detach
};

}  // namespace gfx::cpu
