// The RTDE wire format: big-endian fields, header framing across partial reads, text messages,
// names and types.
#include <gtest/gtest.h>

#include "common/error.h"
#include "real/rtde_protocol.h"

namespace kittwin::real::rtde {
namespace {

TEST(RtdeProtocolTest, HeaderIsBigEndianSizeIncludingItselfThenType) {
  const auto bytes = Encode(PackageType::kRequestProtocolVersion, {0x00, 0x02});
  ASSERT_EQ(bytes.size(), 5u);
  EXPECT_EQ(bytes[0], 0x00);
  EXPECT_EQ(bytes[1], 0x05);
  EXPECT_EQ(bytes[2], 86);  // 'V'
  EXPECT_EQ(bytes[3], 0x00);
  EXPECT_EQ(bytes[4], 0x02);
}

TEST(RtdeProtocolTest, FieldsRoundTripBigEndian) {
  Writer w;
  w.U16(0x1234);
  w.U32(0xDEADBEEF);
  w.I32(-7);
  w.F64(1.5);
  w.U64(0x0102030405060708ULL);
  w.Put(DataType::kVector6d, std::array<double, 6>{1, 2, 3, 4, 5, 6});
  w.Put(DataType::kBool, true);
  w.Put(DataType::kUint8, uint8_t{9});
  EXPECT_EQ(w.bytes()[0], 0x12);
  EXPECT_EQ(w.bytes()[2], 0xDE);
  // 1.5 = 0x3FF8000000000000
  EXPECT_EQ(w.bytes()[10], 0x3F);
  EXPECT_EQ(w.bytes()[11], 0xF8);
  Reader r(w.bytes());
  EXPECT_EQ(r.U16(), 0x1234);
  EXPECT_EQ(r.U32(), 0xDEADBEEFu);
  EXPECT_EQ(r.I32(), -7);
  EXPECT_EQ(r.F64(), 1.5);
  EXPECT_EQ(r.U64(), 0x0102030405060708ULL);
  const auto v6 = std::get<std::array<double, 6>>(r.Get(DataType::kVector6d));
  EXPECT_EQ(v6[5], 6.0);
  EXPECT_EQ(std::get<bool>(r.Get(DataType::kBool)), true);
  EXPECT_EQ(std::get<uint8_t>(r.Get(DataType::kUint8)), 9);
  EXPECT_EQ(r.remaining(), 0u);
  EXPECT_THROW(r.U8(), RuntimeFailure);
}

TEST(RtdeProtocolTest, PutRejectsAMismatchedValue) {
  Writer w;
  EXPECT_THROW(w.Put(DataType::kInt32, 1.0), RuntimeFailure);
}

TEST(RtdeProtocolTest, FramerReassemblesPackagesSplitAnywhere) {
  std::vector<uint8_t> stream;
  for (int i = 0; i < 3; ++i) {
    const auto p = Encode(PackageType::kDataPackage, {uint8_t(i), 1, 2, 3});
    stream.insert(stream.end(), p.begin(), p.end());
  }
  Framer f;
  int got = 0;
  for (uint8_t b : stream) {
    f.Push(&b, 1);
    while (auto p = f.Pop()) {
      EXPECT_EQ(p->type, PackageType::kDataPackage);
      ASSERT_EQ(p->payload.size(), 4u);
      EXPECT_EQ(p->payload[0], got);
      ++got;
    }
  }
  EXPECT_EQ(got, 3);
  const uint8_t bad[3] = {0, 1, 85};
  Framer g;
  g.Push(bad, 3);
  EXPECT_THROW(g.Pop(), RuntimeFailure);
}

TEST(RtdeProtocolTest, TextMessageV2Layout) {
  const auto bytes = EncodeTextMessage({"hi", "src", TextMessage::kWarning});
  ASSERT_EQ(bytes.size(), 1u + 2 + 1 + 3 + 1);
  EXPECT_EQ(bytes[0], 2);
  EXPECT_EQ(bytes[3], 3);
  const TextMessage m = DecodeTextMessage(bytes);
  EXPECT_EQ(m.message, "hi");
  EXPECT_EQ(m.source, "src");
  EXPECT_EQ(m.level, TextMessage::kWarning);
}

TEST(RtdeProtocolTest, TypeNamesAndSizes) {
  EXPECT_EQ(ParseDataType("VECTOR6D"), DataType::kVector6d);
  EXPECT_EQ(ParseDataType("UINT64"), DataType::kUint64);
  EXPECT_FALSE(ParseDataType("NOT_FOUND"));
  EXPECT_FALSE(ParseDataType("IN_USE"));
  EXPECT_EQ(SizeOf(DataType::kVector6d), 48u);
  EXPECT_EQ(SizeOf(DataType::kInt32), 4u);
  EXPECT_STREQ(ToString(DataType::kUint32), "UINT32");
  EXPECT_EQ(SplitNames("a,b,c"), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_TRUE(SplitNames("").empty());
  EXPECT_EQ(JoinNames({"x", "y"}), "x,y");
}

}  // namespace
}  // namespace kittwin::real::rtde
