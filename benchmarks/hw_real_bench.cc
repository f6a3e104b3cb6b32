// Latency of the real-cell protocol clients against the test peers on 127.0.0.1 (loopback: the
// numbers bound the software's share; a real controller adds its network and cycle time).
//   RtdeCommandToAck: write a command id, wait for the control program's ack in a state package
//   RtdeStatePeriod:  time between state packages (counter max_gap_ms: the worst gap)
//   ModbusStatusRead / ModbusCommandWrite: one Robotiq function 4 read / function 16 write
#include <benchmark/benchmark.h>

#include <chrono>
#include <thread>

#include "real/robotiq_gripper.h"
#include "real/rtde_client.h"
#include "real/tcp_socket.h"
#include "real/ur_control_script.h"
#include "serve/robotiq_gripper_peer.h"
#include "serve/ur_controller_peer.h"

namespace kittwin::real {
namespace {

void RtdeCommandToAck(benchmark::State& state) {
  kittwin::serve::UrPeerOptions o;
  kittwin::serve::UrControllerPeer peer(o);
  RtdeOptions ro;
  ro.port = peer.rtde_port();
  ro.watchdog_s = 1.0;
  RtdeClient client(ro);
  client.Connect();
  {
    TcpSocket s = TcpSocket::Connect("127.0.0.1", peer.script_port(), 1.0);
    s.SendAll(ControlScript());
    s.ShutdownWrite();
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  int32_t id = client.Latest().output_int[0];
  for (auto _ : state) {
    RtdeInputs in;
    in.ints[0] = ++id;
    in.ints[1] = static_cast<int32_t>(UrCommand::kStop);
    client.Send(in);
    uint64_t seq = client.Latest().sequence;
    while (true) {
      auto s = client.WaitForNext(seq);
      if (!s) {
        state.SkipWithError("stream lost");
        return;
      }
      seq = s->sequence;
      if (s->output_int[0] == id) break;
    }
  }
}
BENCHMARK(RtdeCommandToAck)->Unit(benchmark::kMillisecond)->Iterations(100);

void RtdeStatePeriod(benchmark::State& state) {
  kittwin::serve::UrControllerPeer peer(kittwin::serve::UrPeerOptions{});
  RtdeOptions ro;
  ro.port = peer.rtde_port();
  ro.watchdog_s = 1.0;
  RtdeClient client(ro);
  client.Connect();
  uint64_t seq = 0;
  if (auto s = client.WaitForNext(0)) seq = s->sequence;
  for (auto _ : state) {
    auto s = client.WaitForNext(seq);
    if (!s) {
      state.SkipWithError("stream lost");
      return;
    }
    seq = s->sequence;
  }
  state.counters["max_gap_ms"] = client.max_gap_s() * 1000.0;
}
BENCHMARK(RtdeStatePeriod)->Unit(benchmark::kMillisecond)->Iterations(250);

void ModbusStatusRead(benchmark::State& state) {
  kittwin::serve::RobotiqGripperPeer peer(kittwin::serve::GripperPeerOptions{});
  RobotiqConfig c;
  c.port = peer.port();
  RobotiqGripper g(c);
  g.Connect();
  for (auto _ : state) benchmark::DoNotOptimize(g.GetStatus());
}
BENCHMARK(ModbusStatusRead)->Unit(benchmark::kMicrosecond);

void ModbusCommandWrite(benchmark::State& state) {
  kittwin::serve::RobotiqGripperPeer peer(kittwin::serve::GripperPeerOptions{});
  RobotiqConfig c;
  c.port = peer.port();
  RobotiqGripper g(c);
  g.Connect();
  uint8_t p = 0;
  for (auto _ : state) g.Command(p++, 128, 100);
}
BENCHMARK(ModbusCommandWrite)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace kittwin::real
