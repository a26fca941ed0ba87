// SPDX-License-Identifier: Apache-2.0
// GdbStub: packets ($payload#checksum, acknowledged with +) over one TCP
// connection, and the commands gdb-multiarch sends to an RV32 target.
#include "gfx/cpu/gdb_stub.h"

#include "gfx/cpu/cpu_system.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

namespace gfx::cpu {

namespace {

const char* const kRegNames[33] = {"zero", "ra", "sp", "gp", "tp", "t0", "t1", "t2", "fp", "s1", "a0",
                                   "a1",   "a2", "a3", "a4", "a5", "a6", "a7", "s2", "s3", "s4", "s5",
                                   "s6",   "s7", "s8", "s9", "s10", "s11", "t3", "t4", "t5", "t6", "pc"};

std::string target_xml() {
  std::string x =
      "<?xml version=\"1.0\"?><!DOCTYPE target SYSTEM \"gdb-target.dtd\"><target version=\"1.0\">"
      "<architecture>riscv:rv32</architecture><feature name=\"org.gnu.gdb.riscv.cpu\">";
  for (unsigned i = 0; i < 33; ++i)
    x += fmt::format("<reg name=\"{}\" bitsize=\"32\" type=\"{}\" regnum=\"{}\"/>", kRegNames[i],
                     i == 32 || i == 1 ? "code_ptr" : i == 2 || i == 8 ? "data_ptr" : "int", i);
  return x + "</feature></target>";
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::uint64_t parse_hex(const std::string& s, std::size_t& pos) {
  std::uint64_t v = 0;
  for (int d; pos < s.size() && (d = hex_digit(s[pos])) >= 0; ++pos) v = v * 16 + static_cast<unsigned>(d);
  return v;
}

std::string hex_bytes(const std::uint8_t* p, std::size_t n) {
  std::string s;
  for (std::size_t i = 0; i < n; ++i) s += fmt::format("{:02x}", p[i]);
  return s;
}

std::string hex_word(std::uint32_t v) {  // little-endian bytes, as the target holds it
  const std::uint8_t b[4] = {static_cast<std::uint8_t>(v), static_cast<std::uint8_t>(v >> 8),
                             static_cast<std::uint8_t>(v >> 16), static_cast<std::uint8_t>(v >> 24)};
  return hex_bytes(b, 4);
}

std::uint32_t word_from_hex(const std::string& s, std::size_t pos) {
  std::uint32_t v = 0;
  for (unsigned i = 0; i < 4 && pos + 2 * i + 1 < s.size(); ++i)
    v |= static_cast<std::uint32_t>(hex_digit(s[pos + 2 * i]) * 16 + hex_digit(s[pos + 2 * i + 1])) << (8 * i);
  return v;
}

}  // namespace

GdbStub::GdbStub(int port) {
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
  if (listen_fd_ < 0) throw std::runtime_error(std::string("cannot make a socket: ") + std::strerror(errno));
  const int one = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(listen_fd_, 1) != 0) {
    const std::string why = std::strerror(errno);
    ::close(listen_fd_);
    throw std::runtime_error(fmt::format("cannot listen on 127.0.0.1:{}: {}", port, why));
  }
  socklen_t len = sizeof a;
  ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len);
  port_ = ntohs(a.sin_port);
}

GdbStub::~GdbStub() {
  if (fd_ >= 0) ::close(fd_);
  if (listen_fd_ >= 0) ::close(listen_fd_);
}

bool GdbStub::connect() {
  if (fd_ >= 0) return true;
  if (gone_) return false;
  do fd_ = ::accept(listen_fd_, nullptr, nullptr);
  while (fd_ < 0 && errno == EINTR && !interrupt_requested());
  if (fd_ < 0) return false;
  const int one = 1;
  ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return true;
}

std::string GdbStub::read_packet() {
  enum { idle, body, sum1, sum2 } state = idle;
  std::string payload;
  int sum = 0, got = 0;
  for (;;) {
    char c = 0;
    const ssize_t n = ::read(fd_, &c, 1);
    if (n < 0 && errno == EINTR && !interrupt_requested()) continue;
    if (n <= 0) return "";
    switch (state) {
      case idle:
        if (c == '$') {
          state = body;
          payload.clear();
          sum = 0;
        } else if (c == 0x03) {
          return "?";  // an interrupt while stopped: report the stop again
        }
        break;
      case body:
        if (c == '#') {
          state = sum1;
        } else {
          payload += c;
          sum = (sum + static_cast<unsigned char>(c)) & 0xff;
        }
        break;
      case sum1:
        got = hex_digit(c) * 16;
        state = sum2;
        break;
      case sum2:
        got += hex_digit(c);
        if (got == sum) {
          (void)!::write(fd_, "+", 1);
          return payload;
        }
        (void)!::write(fd_, "-", 1);
        state = idle;
        break;
    }
  }
}

void GdbStub::send(const std::string& payload) {
  unsigned sum = 0;
  for (char c : payload) sum += static_cast<unsigned char>(c);
  const std::string packet = fmt::format("${}#{:02x}", payload, sum & 0xffu);
  for (int attempt = 0; attempt < 3; ++attempt) {
    if (::write(fd_, packet.data(), packet.size()) != static_cast<ssize_t>(packet.size())) return;
    char ack = 0;
    while (::read(fd_, &ack, 1) == 1 && ack != '+' && ack != '-') {
    }
    if (ack != '-') return;
  }
}

Debugger::Resume GdbStub::stopped(DebugTarget& target, int signal) {
  signal_ = signal;
  if (!connect()) return Resume::detach;
  if (!first_stop_) send(fmt::format("S{:02x}", signal));  // the answer to c or s
  first_stop_ = false;
  Resume storage = Resume::cont;
  for (;;) {
    const std::string p = read_packet();
    if (p.empty()) {  // GDB went away: go on without it
      ::close(fd_);
      fd_ = -1;
      gone_ = true;
      return Resume::detach;
    }
    Resume* resume = nullptr;
    const std::string reply = handle(p, target, resume, storage);
    if (resume) return *resume;
    send(reply);
  }
}

void GdbStub::ended(int exit_code, int signal) {
  if (fd_ < 0) return;
  send(signal ? fmt::format("X{:02x}", signal) : fmt::format("W{:02x}", exit_code & 0xff));
  ::close(fd_);
  fd_ = -1;
  gone_ = true;
}

std::string GdbStub::handle(const std::string& p, DebugTarget& t, Resume*& resume, Resume& storage) {
  auto go = [&](Resume r) {
    storage = r;
    resume = &storage;
    return std::string();
  };
  std::size_t pos = 1;
  switch (p[0]) {
    case '?': return fmt::format("S{:02x}", signal_);
    case 'g': {
      std::string s;
      for (unsigned i = 0; i <= DebugTarget::kPc; ++i) s += hex_word(t.reg(i));
      return s;
    }
    case 'G':
      for (unsigned i = 0; i <= DebugTarget::kPc && 1 + 8 * i + 8 <= p.size(); ++i) t.set_reg(i, word_from_hex(p, 1 + 8 * i));
      return "OK";
    case 'p': {
      const auto n = static_cast<unsigned>(parse_hex(p, pos));
      return n <= DebugTarget::kPc ? hex_word(t.reg(n)) : "xxxxxxxx";
    }
    case 'P': {
      const auto n = static_cast<unsigned>(parse_hex(p, pos));
      if (n <= DebugTarget::kPc && pos < p.size() && p[pos] == '=') t.set_reg(n, word_from_hex(p, pos + 1));
      return "OK";
    }
    case 'm': {
      const auto addr = static_cast<std::uint32_t>(parse_hex(p, pos));
      ++pos;
      const std::size_t len = std::min<std::uint64_t>(parse_hex(p, pos), 4096);
      std::vector<std::uint8_t> buf(len);
      return t.read_memory(addr, buf.data(), len) ? hex_bytes(buf.data(), len) : "E01";
    }
    case 'M':
    case 'X': {
      const auto addr = static_cast<std::uint32_t>(parse_hex(p, pos));
      ++pos;
      const std::size_t len = parse_hex(p, pos);
      const std::size_t colon = p.find(':');
      if (colon == std::string::npos) return "E02";
      std::vector<std::uint8_t> buf;
      for (std::size_t i = colon + 1; i < p.size() && buf.size() < len;) {
        if (p[0] == 'M') {
          buf.push_back(static_cast<std::uint8_t>(hex_digit(p[i]) * 16 + hex_digit(p[i + 1])));
          i += 2;
        } else if (p[i] == 0x7d && i + 1 < p.size()) {  // escaped byte
          buf.push_back(static_cast<std::uint8_t>(p[i + 1] ^ 0x20));
          i += 2;
        } else {
          buf.push_back(static_cast<std::uint8_t>(p[i++]));
        }
      }
      return buf.size() == len && (len == 0 || t.write_memory(addr, buf.data(), len)) ? "OK" : "E03";
    }
    case 'Z':
    case 'z': {
      if (p.size() < 3 || (p[1] != '0' && p[1] != '1')) return "";  // watchpoints: not supported
      pos = 3;
      t.set_breakpoint(static_cast<std::uint32_t>(parse_hex(p, pos)), p[0] == 'Z');
      return "OK";
    }
    case 'c':
      if (p.size() > 1) t.set_reg(DebugTarget::kPc, static_cast<std::uint32_t>(parse_hex(p, pos)));
      return go(Resume::cont);
    case 's':
      if (p.size() > 1) t.set_reg(DebugTarget::kPc, static_cast<std::uint32_t>(parse_hex(p, pos)));
      return go(Resume::step);
    case 'D':
      send("OK");
      ::close(fd_);
      fd_ = -1;
      gone_ = true;
      return go(Resume::detach);
    case 'k':
      ::close(fd_);
      fd_ = -1;
      gone_ = true;
      return go(Resume::kill);
    case 'H': return "OK";
    case 'q':
      if (p.rfind("qSupported", 0) == 0) return "PacketSize=4000;qXfer:features:read+;swbreak+;hwbreak+";
      if (p.rfind("qXfer:features:read:target.xml:", 0) == 0) {
        pos = std::strlen("qXfer:features:read:target.xml:");
        const std::size_t off = parse_hex(p, pos);
        ++pos;
        const std::size_t len = parse_hex(p, pos);
        const std::string xml = target_xml();
        if (off >= xml.size()) return "l";
        const std::string part = xml.substr(off, len);
        return (off + part.size() >= xml.size() ? "l" : "m") + part;
      }
      if (p == "qAttached") return "1";
      if (p == "qC") return "QC1";
      if (p == "qfThreadInfo") return "m1";
      if (p == "qsThreadInfo") return "l";
      if (p.rfind("qSymbol", 0) == 0) return "OK";
      return "";
    case 'T': return "OK";  // thread 1 is alive
    default: return "";
  }
}

}  // namespace gfx::cpu
