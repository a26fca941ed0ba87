// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: access sequences against the register bank
// (ip/register_bank), a TLM-2.0 target in SystemC.
//
// SystemC elaborates once per process, so the bench (bank, a fake
// accelerator, an initiator thread) is built on the first input and every
// input runs as one phase of the same simulation: a soft reset through
// CONTROL, then the input's accesses, then a wait until the fake accelerator
// is idle again (no vertex queued, no frame-done pending), so that one input
// cannot leave work for the next.
//
// Input: records of a kind byte and its fields (Bytes: zeros past the end):
//   bus access      command, address (a mapped register, any offset in the
//                   bank, or any 64-bit address), data length, streaming
//                   width, byte enables, 8 data bytes;
//   debug access    transport_dbg read or write of up to 64 bytes;
//   wait            up to 255 ns, so the fake drains and finishes frames;
//   firmware steps  enable, start a frame, push a vertex, end a frame, a
//                   ZBT window access (so deep states are reached often).
// Invariants, after every access:
// - the response is the one the bank's documented bus rules give, worked
//   out here from the address, length, streaming width and byte enables
//   against the register offsets of gfx3d_regs.h;
// - an error response counts one bus error, sets ERROR.BUS and
//   IRQ_STATUS.ERROR, and writes exactly one log line naming the address;
// - a write to a read-only register is answered OK, sets ERROR.RO_WRITE and
//   writes one log line naming the register; every log line is one line;
// - the interrupt output follows IRQ_STATUS & IRQ_ENABLE;
// - the fake accelerator sees vertices only inside a frame, FRAME_START only
//   when enabled and idle, matrix rows 0-3 of matrices 0-3, ZBT addresses
//   below its size, and exactly the vertices the bank counts as pushed
//   (none dropped while the FIFO is full: those accesses stall);
// - transport_dbg transfers whole registers only, at most the length asked,
//   and has no side effects on the accelerator.
#include <cstdint>
#include <cstring>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>

#include "fuzz_check.h"
#include "gfx/log/log.h"
#include "gfx/register_bank/register_bank.h"
#include "script_initiator.h"  // ip/register_bank/tests

// libsystemc refers to sc_main; libFuzzer owns main().
int sc_main(int, char*[]) { return 0; }

namespace {

using namespace gfx::register_bank;
using sc_core::sc_time;
using sc_core::SC_NS;

constexpr std::uint64_t kBase = 0x80000000u;

const std::uint32_t kOffsets[] = {
    GFX3D_REG_ID,           GFX3D_REG_VERSION,          GFX3D_REG_CONTROL,
    GFX3D_REG_STATUS,       GFX3D_REG_ERROR,            GFX3D_REG_IRQ_ENABLE,
    GFX3D_REG_IRQ_STATUS,   GFX3D_REG_MATRIX_SEL,       GFX3D_REG_MATRIX_DATA0,
    GFX3D_REG_MATRIX_DATA1, GFX3D_REG_MATRIX_DATA2,     GFX3D_REG_MATRIX_DATA3,
    GFX3D_REG_COLOR,        GFX3D_REG_BACKGROUND,       GFX3D_REG_CLIP_VOLUME,
    GFX3D_REG_CLIP_ZMIN,    GFX3D_REG_VERTEX_X,         GFX3D_REG_VERTEX_Y,
    GFX3D_REG_VERTEX_Z,     GFX3D_REG_VERTEX_W,         GFX3D_REG_FRAME_START,
    GFX3D_REG_FRAME_END,    GFX3D_REG_CNT_VERTICES_IN,  GFX3D_REG_CNT_LINES_IN,
    GFX3D_REG_CNT_LINES_DRAWN, GFX3D_REG_CNT_LINES_CLIPPED, GFX3D_REG_CNT_LINES_REJECTED,
    GFX3D_REG_CNT_PIXELS_WRITTEN, GFX3D_REG_CNT_FLOAT_OVERFLOW, GFX3D_REG_CNT_FLOAT_UNDERFLOW,
    GFX3D_REG_CNT_FLOAT_INVALID, GFX3D_REG_CNT_FLOAT_DIV_BY_ZERO, GFX3D_REG_CNT_FRAMES_DONE,
    GFX3D_REG_ZBT_ADDR,     GFX3D_REG_ZBT_DATA,         GFX3D_REG_ZBT_WDATA_HI,
    GFX3D_REG_ZBT_RDATA_HI, GFX3D_REG_ZBT_LANES,
};
constexpr std::size_t kRegisterCount = sizeof kOffsets / sizeof kOffsets[0];

bool mapped(std::uint64_t offset) {
  for (std::uint32_t o : kOffsets)
    if (o == offset) return true;
  return false;
}

// The accelerator behind the bank: a 3-vertex input FIFO that a thread
// drains one vertex every 7 ns, frames finished 40 ns after FRAME_END, a
// 64-word ZBT. It checks what the bank may ask of it.
struct FakeAccelerator : sc_core::sc_module, AcceleratorPort {
  RegisterBank* bank = nullptr;
  std::deque<HostVertex> fifo;
  std::uint64_t vertices = 0;  // pushed since the bench began
  int frames_pending = 0;      // FRAME_END seen, frame-done not yet reported
  std::vector<std::uint64_t> zbt = std::vector<std::uint64_t>(64, 0);
  std::uint64_t generation = 0;  // soft resets so far
  bool in_debug = false;       // inside a transport_dbg call
  std::uint64_t calls = 0;     // every call from the bank
  sc_core::sc_event pushed, ended, space;

  SC_HAS_PROCESS(FakeAccelerator);
  explicit FakeAccelerator(const sc_core::sc_module_name& n) : sc_module(n) {
    SC_THREAD(drain);
    SC_THREAD(finish_frames);
  }

  void drain() {
    for (;;) {
      while (fifo.empty()) wait(pushed);
      wait(7, SC_NS);
      if (!fifo.empty()) fifo.pop_front();  // a soft reset may have emptied it
      space.notify();
    }
  }
  void finish_frames() {
    for (;;) {
      while (frames_pending == 0) wait(ended);
      const std::uint64_t gen = generation;
      wait(40, SC_NS);
      if (gen != generation) continue;  // a soft reset dropped the frame
      --frames_pending;
      bank->notify_frame_done();
    }
  }
  bool idle() const { return fifo.empty() && frames_pending == 0; }

  void called(const char* what) {
    ++calls;
    FUZZ_CHECK(!in_debug, "transport_dbg caused {}", what);
  }
  // The pipeline is emptied: queued vertices and frames being drawn go.
  void soft_reset() override {
    called("soft_reset");
    fifo.clear();
    frames_pending = 0;
    ++generation;
    space.notify();
  }
  void load_matrix_row(MatrixSel m, unsigned row, const std::array<float, 4>&) override {
    called("load_matrix_row");
    FUZZ_CHECK(static_cast<unsigned>(m) < 4 && row < 4, "matrix {} row {}", static_cast<unsigned>(m), row);
  }
  void frame_start(const FrameConfig& c) override {
    called("frame_start");
    FUZZ_CHECK(bank->control.peek() & GFX3D_CONTROL_ENABLE, "FRAME_START reached the pipeline while disabled");
    FUZZ_CHECK(frames_pending == 0, "FRAME_START reached the pipeline while a frame is still drawing");
    FUZZ_CHECK(static_cast<unsigned>(c.clip_volume) < GFX3D_CLIP_VOLUME_COUNT, "clip volume {}",
               static_cast<unsigned>(c.clip_volume));
  }
  void push_vertex(const HostVertex&, sc_time&) override {
    called("push_vertex");
    FUZZ_CHECK(bank->frame_state() == FrameState::open, "a vertex reached the pipeline outside a frame");
    while (fifo.size() >= 3) wait(space);  // the bus access stalls; nothing is dropped
    fifo.push_back(HostVertex{});
    ++vertices;
    pushed.notify(sc_core::SC_ZERO_TIME);
  }
  void frame_end(sc_time&) override {
    called("frame_end");
    ++frames_pending;
    ended.notify(sc_core::SC_ZERO_TIME);
  }
  Status status() const override {
    return Status{!fifo.empty(), static_cast<unsigned>(fifo.size()), fifo.size() >= 3};
  }
  Counters counters() const override {
    Counters c;
    c.vertices_in = vertices;
    return c;
  }
  std::uint32_t zbt_words() const override { return static_cast<std::uint32_t>(zbt.size()); }
  std::uint64_t zbt_read(std::uint32_t addr, sc_time&) override {
    called("zbt_read");
    FUZZ_CHECK(addr < zbt.size(), "ZBT read at {} of {} words", addr, zbt.size());
    return zbt[addr];
  }
  void zbt_write(std::uint32_t addr, std::uint64_t data, unsigned lanes, sc_time&) override {
    called("zbt_write");
    FUZZ_CHECK(addr < zbt.size(), "ZBT write at {} of {} words", addr, zbt.size());
    FUZZ_CHECK(data < (std::uint64_t{1} << 36) && lanes < 16, "ZBT word {:#x} lanes {:#x}", data, lanes);
    for (unsigned k = 0; k < 4; ++k)
      if (lanes & (1u << k)) {
        const std::uint64_t lane = std::uint64_t{0x1FF} << (9 * k);
        zbt[addr] = (zbt[addr] & ~lane) | (data & lane);
      }
  }
};

struct Bench {
  FakeAccelerator accel{"accel"};
  sc_core::sc_signal<bool> irq{"irq"};
  RegisterBank bank{"bank", accel, BankOptions{kBase, sc_time(1, SC_NS)}};
  gfx::register_bank::test::ScriptInitiator cpu{"cpu"};
  std::vector<std::string> log;
  gfx::log::Capture capture{[this](const std::string& line) { log.push_back(line); }};  // module regs and the rest

  Bench() {
    accel.bank = &bank;
    cpu.socket.bind(bank.bus);
    bank.irq(irq);
  }

  void run(std::function<void()> script) {
    cpu.job = std::move(script);
    cpu.go.notify(sc_core::SC_ZERO_TIME);
    sc_core::sc_start();
  }
};

Bench& bench() {
  static Bench* b = [] {
    sc_core::sc_report_handler::set_actions(sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
    return new Bench;
  }();
  return *b;
}

void check_irq(Bench& b) {
  const bool level = (b.bank.irq_status.peek() & b.bank.irq_enable.peek() & GFX3D_IRQ_MASK) != 0;
  FUZZ_CHECK(b.bank.irq_level() == level, "irq level {} with IRQ_STATUS {:#x} IRQ_ENABLE {:#x}", b.bank.irq_level(),
             b.bank.irq_status.peek(), b.bank.irq_enable.peek());
}

std::string response_name(tlm::tlm_response_status s) {
  tlm::tlm_generic_payload p;
  p.set_response_status(s);
  return p.get_response_string();
}

struct BusAccess {
  tlm::tlm_command cmd;
  std::uint64_t addr;
  unsigned len, width;
  bool byte_enables;
  unsigned char data[8];
};

// One bus access and the checks on it.
void bus_access(Bench& b, BusAccess a) {
  unsigned char buffer[8];
  std::memcpy(buffer, a.data, 8);
  unsigned char enables[8];
  std::memset(enables, 0xFF, sizeof enables);
  tlm::tlm_generic_payload tx;
  tx.set_command(a.cmd);
  tx.set_address(a.addr);
  tx.set_data_ptr(buffer);
  tx.set_data_length(a.len);
  tx.set_streaming_width(a.width);
  tx.set_byte_enable_ptr(a.byte_enables ? enables : nullptr);
  tx.set_byte_enable_length(a.byte_enables ? a.len : 0);
  tx.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);

  // The bank's documented rules, in its order.
  const std::uint64_t offset = a.addr - kBase;
  tlm::tlm_response_status want = tlm::TLM_OK_RESPONSE;
  if (a.cmd == tlm::TLM_IGNORE_COMMAND) want = tlm::TLM_OK_RESPONSE;
  else if (a.addr < kBase || offset >= GFX3D_REG_SPAN || offset % 4 != 0) want = tlm::TLM_ADDRESS_ERROR_RESPONSE;
  else if (a.len != 4 || a.width != 4) want = tlm::TLM_BURST_ERROR_RESPONSE;
  else if (a.byte_enables) want = tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE;
  else if (!mapped(offset)) want = tlm::TLM_ADDRESS_ERROR_RESPONSE;
  const Register* reg = want == tlm::TLM_OK_RESPONSE && a.cmd != tlm::TLM_IGNORE_COMMAND
                            ? b.bank.find(static_cast<std::uint32_t>(offset))
                            : nullptr;
  const bool ro_write = reg && a.cmd == tlm::TLM_WRITE_COMMAND && reg->access() == gfx::register_bank::Access::ro;

  const BankStats before = b.bank.stats();
  const std::size_t log_before = b.log.size();
  const std::uint64_t vertices_before = b.accel.vertices;
  sc_time delay = sc_core::SC_ZERO_TIME;
  b.cpu.socket->b_transport(tx, delay);
  const BankStats& after = b.bank.stats();

  FUZZ_CHECK(tx.get_response_status() == want, "{} at {:#x} len {} width {} be {}: response {}, the rules say {}",
             a.cmd == tlm::TLM_READ_COMMAND ? "read" : a.cmd == tlm::TLM_WRITE_COMMAND ? "write" : "ignore", a.addr,
             a.len, a.width, a.byte_enables, tx.get_response_string(), response_name(want));
  for (std::size_t i = log_before; i < b.log.size(); ++i)
    FUZZ_CHECK(b.log[i].find('\n') == std::string::npos, "log line with a newline: {}", b.log[i]);
  if (want != tlm::TLM_OK_RESPONSE) {
    FUZZ_CHECK(after.bus_errors == before.bus_errors + 1, "bus errors {} -> {}", before.bus_errors, after.bus_errors);
    FUZZ_CHECK(b.log.size() == log_before + 1, "{} log lines for one bus error", b.log.size() - log_before);
    FUZZ_CHECK(b.log.back().find(fmt::format("0x{:08x}", a.addr)) != std::string::npos,
               "the log line does not name the address {:#x}: {}", a.addr, b.log.back());
    FUZZ_CHECK((b.bank.error.peek() & GFX3D_ERR_BUS) && (b.bank.irq_status.peek() & GFX3D_IRQ_ERROR),
               "ERROR {:#x} IRQ_STATUS {:#x} after a bus error", b.bank.error.peek(), b.bank.irq_status.peek());
    FUZZ_CHECK(std::memcmp(buffer, a.data, 8) == 0, "an access refused with an error changed the data buffer");
  } else {
    FUZZ_CHECK(after.bus_errors == before.bus_errors, "bus error counted on an OK response");
  }
  if (ro_write) {
    FUZZ_CHECK(after.ro_writes == before.ro_writes + 1, "read-only write not counted");
    FUZZ_CHECK(b.log.size() == log_before + 1 && b.log.back().find(reg->name()) != std::string::npos,
               "{} log lines for a write to {}", b.log.size() - log_before, reg->name());
    FUZZ_CHECK(b.bank.error.peek() & GFX3D_ERR_RO_WRITE, "ERROR.RO_WRITE not set");
  }
  FUZZ_CHECK(b.accel.vertices - vertices_before == after.vertices_pushed - before.vertices_pushed,
             "the bank counted {} vertices pushed, the pipeline got {}", after.vertices_pushed - before.vertices_pushed,
             b.accel.vertices - vertices_before);
  check_irq(b);
  // The output follows within a delta. Only the frame-done report of the
  // fake (from its own thread) changes the level meanwhile, and only upward.
  const bool level = b.bank.irq_level();
  sc_core::wait(delay + sc_time(3, SC_NS));
  if (b.bank.irq_level() == level)
    FUZZ_CHECK(b.irq.read() == level, "the irq output {} lags the level {}", b.irq.read(), level);
}

void debug_access(Bench& b, bool write, std::uint64_t addr, unsigned len, gfx::fuzz::Bytes& in) {
  std::vector<unsigned char> buffer(len);
  for (auto& c : buffer) c = in.byte();
  tlm::tlm_generic_payload tx;
  tx.set_command(write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
  tx.set_address(addr);
  tx.set_data_ptr(buffer.data());
  tx.set_data_length(len);
  const std::uint64_t calls = b.accel.calls;
  const BankStats before = b.bank.stats();
  b.accel.in_debug = true;
  const unsigned done = b.cpu.socket->transport_dbg(tx);
  b.accel.in_debug = false;
  FUZZ_CHECK(done <= len && done % 4 == 0, "transport_dbg of {} bytes at {:#x} moved {}", len, addr, done);
  FUZZ_CHECK(b.accel.calls == calls && b.bank.stats().reads == before.reads && b.bank.stats().writes == before.writes,
             "transport_dbg had side effects");
}

void write_reg(Bench& b, std::uint32_t offset, std::uint32_t value) {
  BusAccess a{tlm::TLM_WRITE_COMMAND, kBase + offset, 4, 4, false, {}};
  std::memcpy(a.data, &value, 4);
  bus_access(b, a);
}

void run_input(Bench& b, gfx::fuzz::Bytes& in) {
  write_reg(b, GFX3D_REG_CONTROL, GFX3D_CONTROL_SOFT_RESET);
  for (int steps = 0; !in.empty() && steps < 4096; ++steps) {
    const unsigned kind = in.byte() % 12;
    switch (kind) {
      case 0:
      case 1:
      case 2:
      case 3: {
        BusAccess a{};
        const unsigned c = in.byte();
        a.cmd = c % 8 == 7 ? tlm::TLM_IGNORE_COMMAND : (c & 1) ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND;
        const unsigned where = in.byte() % 4;
        if (where <= 1) a.addr = kBase + kOffsets[in.byte() % kRegisterCount];
        else if (where == 2) a.addr = kBase + in.take<std::uint16_t>() % (GFX3D_REG_SPAN + 16);
        else a.addr = in.take<std::uint64_t>();
        const unsigned shape = in.byte();
        a.len = shape % 4 != 0 ? 4 : in.byte() % 9;
        a.width = shape % 8 != 4 ? a.len : in.byte() % 9;
        a.byte_enables = shape % 16 == 15;
        for (auto& d : a.data) d = in.byte();
        bus_access(b, a);
        break;
      }
      case 4: {
        const bool write = in.byte() & 1;
        const std::uint64_t addr = kBase + in.take<std::uint16_t>() % (GFX3D_REG_SPAN + 16) - 8;
        debug_access(b, write, addr, in.byte() % 65, in);
        break;
      }
      case 5: sc_core::wait(in.byte(), SC_NS); break;
      case 6: write_reg(b, GFX3D_REG_CONTROL, GFX3D_CONTROL_ENABLE | (in.byte() & 0x3Cu)); break;
      case 7: write_reg(b, GFX3D_REG_FRAME_START, 1); break;
      case 8:
        for (std::uint32_t r : {GFX3D_REG_VERTEX_X, GFX3D_REG_VERTEX_Y, GFX3D_REG_VERTEX_Z, GFX3D_REG_VERTEX_W})
          write_reg(b, r, in.take<std::uint32_t>());
        break;
      case 9: write_reg(b, GFX3D_REG_FRAME_END, 1); break;
      case 10: write_reg(b, GFX3D_REG_ZBT_ADDR, in.byte()); break;
      default: write_reg(b, GFX3D_REG_IRQ_ENABLE, in.byte()); break;
    }
  }
  // Leave nothing behind for the next input.
  while (!b.accel.idle()) sc_core::wait(10, SC_NS);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bench& b = bench();
  b.log.clear();
  gfx::fuzz::Bytes in(data, size);
  b.run([&] { run_input(b, in); });
  return 0;
}
