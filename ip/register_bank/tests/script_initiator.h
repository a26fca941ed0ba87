// SPDX-License-Identifier: Apache-2.0
// A scripted TLM initiator for the register bank's test bench
// (bank_bench.h) and its fuzz target (tests/fuzz/fuzz_register_bank.cpp):
// a job (a script of accesses) runs on an SC_THREAD, so it can call
// b_transport, which may wait; the simulation pauses when it is done.
#pragma once

#include <cstdint>
#include <functional>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>

namespace gfx::register_bank::test {

// Runs test scripts on an SC_THREAD so they can call b_transport (which may
// wait). Strictly timed: waits each access's delay.
struct ScriptInitiator : sc_core::sc_module {
  tlm_utils::simple_initiator_socket<ScriptInitiator> socket{"socket"};
  std::function<void()> job;
  sc_core::sc_event go;

  SC_HAS_PROCESS(ScriptInitiator);
  explicit ScriptInitiator(const sc_core::sc_module_name& n) : sc_module(n) { SC_THREAD(run); }

  void run() {
    for (;;) {
      while (!job) wait(go);
      job();
      job = nullptr;
      sc_core::sc_pause();
    }
  }

  // One access; returns the response. data has len bytes.
  tlm::tlm_response_status access(tlm::tlm_command cmd, std::uint64_t addr, unsigned char* data,
                                  unsigned len, unsigned char* byte_enables = nullptr,
                                  unsigned streaming_width = 0) {
    tlm::tlm_generic_payload tx;
    tx.set_command(cmd);
    tx.set_address(addr);
    tx.set_data_ptr(data);
    tx.set_data_length(len);
    tx.set_streaming_width(streaming_width ? streaming_width : len);
    tx.set_byte_enable_ptr(byte_enables);
    tx.set_byte_enable_length(byte_enables ? len : 0);
    tx.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
    socket->b_transport(tx, delay);
    wait(delay + sc_core::sc_time(10, sc_core::SC_NS));  // 10 ns per access
    return tx.get_response_status();
  }
  unsigned debug(tlm::tlm_command cmd, std::uint64_t addr, unsigned char* data, unsigned len) {
    tlm::tlm_generic_payload tx;
    tx.set_command(cmd);
    tx.set_address(addr);
    tx.set_data_ptr(data);
    tx.set_data_length(len);
    return socket->transport_dbg(tx);
  }
};

}  // namespace gfx::register_bank::test
