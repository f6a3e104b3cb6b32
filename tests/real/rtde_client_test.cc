// RtdeClient against the UR controller peer: handshake, decoded state stream, and the clear
// failures (refused version, unknown output, input register in use, nobody listening), plus the
// watchdog and a closed connection reported through health().
#include <gtest/gtest.h>

#include "common/error.h"
#include "real/rtde_client.h"
#include "serve/ur_controller_peer.h"

namespace kittwin::real {
namespace {

using serve::UrControllerPeer;
using serve::UrPeerOptions;

RtdeOptions OptionsFor(const UrControllerPeer& peer) {
  RtdeOptions o;
  o.port = peer.rtde_port();
  o.watchdog_s = 0.3;
  return o;
}

std::string ConnectError(const UrControllerPeer& peer) {
  RtdeClient client(OptionsFor(peer));
  try {
    client.Connect();
  } catch (const RuntimeFailure& e) {
    return e.what();
  }
  return "";
}

TEST(RtdeClientTest, HandshakeThenStateAt125Hz) {
  UrPeerOptions o;
  o.q0 << 0.1, -1.0, 1.2, -1.3, -1.5, 0.6;
  o.robot_mode = 7;
  o.safety_mode = 1;
  UrControllerPeer peer(o);
  RtdeClient client(OptionsFor(peer));
  client.Connect();
  EXPECT_TRUE(client.streaming());
  EXPECT_EQ(client.controller_version().major, 3u);
  uint64_t seq = 0;
  RtdeState s;
  for (int i = 0; i < 10; ++i) {
    auto next = client.WaitForNext(seq);
    ASSERT_TRUE(next) << client.health_message();
    EXPECT_GT(next->sequence, seq);
    seq = next->sequence;
    s = *next;
  }
  EXPECT_DOUBLE_EQ(s.actual_q[0], 0.1);
  EXPECT_DOUBLE_EQ(s.actual_q[5], 0.6);
  EXPECT_EQ(s.robot_mode, 7);
  EXPECT_EQ(s.safety_mode, 1);
  EXPECT_EQ(s.runtime_state, 1u);  // no program yet
  EXPECT_GT(s.timestamp_s, 0.0);
  EXPECT_NE(s.actual_TCP_pose[2], 0.0);
  RtdeInputs in;
  in.ints[0] = 5;
  EXPECT_TRUE(client.Send(in));
  client.Close();
  EXPECT_EQ(client.health(), RtdeHealth::kNotConnected);
}

TEST(RtdeClientTest, RejectedProtocolVersion) {
  UrPeerOptions o;
  o.accept_protocol_v2 = false;
  UrControllerPeer peer(o);
  const std::string e = ConnectError(peer);
  EXPECT_NE(e.find("rejected RTDE protocol version 2"), std::string::npos) << e;
  EXPECT_NE(e.find("127.0.0.1:" + std::to_string(peer.rtde_port())), std::string::npos) << e;
}

TEST(RtdeClientTest, UnknownOutputVariableIsNamed) {
  UrPeerOptions o;
  o.unknown_outputs = {"actual_TCP_pose"};
  UrControllerPeer peer(o);
  const std::string e = ConnectError(peer);
  EXPECT_NE(e.find("unknown variable(s): actual_TCP_pose (NOT_FOUND)"), std::string::npos) << e;
}

TEST(RtdeClientTest, InputRegisterInUseIsNamed) {
  UrPeerOptions o;
  o.inputs_in_use = {"input_int_register_24", "input_double_register_30"};
  UrControllerPeer peer(o);
  const std::string e = ConnectError(peer);
  EXPECT_NE(e.find("already in use"), std::string::npos) << e;
  EXPECT_NE(e.find("input_int_register_24, input_double_register_30"), std::string::npos) << e;
}

TEST(RtdeClientTest, NobodyListening) {
  int port;
  {
    TcpListener l;
    port = l.port();
  }
  RtdeOptions o;
  o.port = port;
  RtdeClient client(o);
  try {
    client.Connect();
    FAIL();
  } catch (const RuntimeFailure& e) {
    EXPECT_NE(std::string(e.what()).find("cannot connect to 127.0.0.1:" + std::to_string(port)),
              std::string::npos)
        << e.what();
  }
}

TEST(RtdeClientTest, LatePackageTripsTheWatchdog) {
  UrPeerOptions o;
  o.fault = UrPeerOptions::Fault::kSlowPacket;
  o.fault_after_setpoints = 0;
  o.slow_packet_delay_s = 0.5;
  UrControllerPeer peer(o);
  RtdeOptions ro = OptionsFor(peer);
  ro.watchdog_s = 0.1;
  RtdeClient client(ro);
  client.Connect();
  uint64_t seq = 0;
  for (int i = 0; i < 200 && client.streaming(); ++i) {
    if (auto s = client.WaitForNext(seq)) seq = s->sequence;
  }
  EXPECT_EQ(client.health(), RtdeHealth::kWatchdog);
  EXPECT_NE(client.health_message().find("no state package for"), std::string::npos);
  EXPECT_FALSE(client.WaitForNext(seq));
}

TEST(RtdeClientTest, ClosedConnectionIsReported) {
  UrPeerOptions o;
  o.fault = UrPeerOptions::Fault::kDropConnection;
  o.fault_after_setpoints = 0;
  UrControllerPeer peer(o);
  RtdeClient client(OptionsFor(peer));
  client.Connect();
  uint64_t seq = 0;
  for (int i = 0; i < 200 && client.streaming(); ++i) {
    if (auto s = client.WaitForNext(seq)) seq = s->sequence;
  }
  EXPECT_EQ(client.health(), RtdeHealth::kDisconnected);
  EXPECT_NE(client.health_message().find("closed"), std::string::npos);
}

}  // namespace
}  // namespace kittwin::real
