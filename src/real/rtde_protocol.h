// The Universal Robots RTDE wire format (protocol version 2), shared by the client and the test
// peer: package header (uint16 size including the 3 header bytes + uint8 type, big-endian),
// package types, field data types and their big-endian encoding. Decoding past the end of a
// package throws RuntimeFailure (a malformed package is a device failure, not user input).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace kittwin::real::rtde {

constexpr uint16_t kProtocolVersion = 2;
constexpr int kDefaultPort = 30004;

enum class PackageType : uint8_t {
  kRequestProtocolVersion = 86,  // 'V'
  kGetUrControlVersion = 118,    // 'v'
  kTextMessage = 77,             // 'M'
  kDataPackage = 85,             // 'U'
  kSetupOutputs = 79,            // 'O'
  kSetupInputs = 73,             // 'I'
  kStart = 83,                   // 'S'
  kPause = 80,                   // 'P'
};

enum class DataType {
  kBool,
  kUint8,
  kUint32,
  kUint64,
  kInt32,
  kDouble,
  kVector3d,
  kVector6d,
  kVector6Int32,
  kVector6Uint32,
};

/// "DOUBLE" -> kDouble, ...; nullopt for anything else (e.g. NOT_FOUND, IN_USE).
std::optional<DataType> ParseDataType(std::string_view name);
const char* ToString(DataType type);
size_t SizeOf(DataType type);  // bytes on the wire

using Value =
    std::variant<bool, uint8_t, uint32_t, uint64_t, int32_t, double, std::array<double, 3>,
                 std::array<double, 6>, std::array<int32_t, 6>, std::array<uint32_t, 6>>;
/// The zero value of a type (the variant alternative that matches it).
Value ZeroValue(DataType type);
/// The value as a double (vectors: their first element); for logs and simple registers.
double AsDouble(const Value& v);

/// Big-endian payload writer.
class Writer {
 public:
  void U8(uint8_t v) { bytes_.push_back(v); }
  void U16(uint16_t v);
  void U32(uint32_t v);
  void U64(uint64_t v);
  void I32(int32_t v) { U32(static_cast<uint32_t>(v)); }
  void F64(double v);
  void Raw(std::string_view s) { bytes_.insert(bytes_.end(), s.begin(), s.end()); }
  /// Writes `v` as `type`; throws RuntimeFailure if the alternative does not match the type.
  void Put(DataType type, const Value& v);
  const std::vector<uint8_t>& bytes() const { return bytes_; }

 private:
  std::vector<uint8_t> bytes_;
};

/// Big-endian payload reader; throws RuntimeFailure when reading past the end.
class Reader {
 public:
  Reader(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  explicit Reader(const std::vector<uint8_t>& v) : Reader(v.data(), v.size()) {}
  uint8_t U8();
  uint16_t U16();
  uint32_t U32();
  uint64_t U64();
  int32_t I32() { return static_cast<int32_t>(U32()); }
  double F64();
  std::string Bytes(size_t n);
  std::string Rest() { return Bytes(size_ - pos_); }
  Value Get(DataType type);
  size_t remaining() const { return size_ - pos_; }

 private:
  void Need(size_t n) const;
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

struct Package {
  PackageType type;
  std::vector<uint8_t> payload;
};

/// Header + payload as sent on the wire.
std::vector<uint8_t> Encode(PackageType type, const std::vector<uint8_t>& payload);

/// Accumulates received bytes and pops complete packages (TCP delivers a byte stream).
class Framer {
 public:
  void Push(const uint8_t* data, size_t size) { buffer_.insert(buffer_.end(), data, data + size); }
  /// The next complete package, if any; throws RuntimeFailure on a header with size < 3.
  std::optional<Package> Pop();

 private:
  std::vector<uint8_t> buffer_;
};

/// A text message (protocol v2 layout: uint8 length + message, uint8 length + source, uint8 level).
struct TextMessage {
  enum Level : uint8_t { kException = 0, kError = 1, kWarning = 2, kInfo = 3 };
  std::string message;
  std::string source;
  uint8_t level = kInfo;
};
std::vector<uint8_t> EncodeTextMessage(const TextMessage& m);
TextMessage DecodeTextMessage(const std::vector<uint8_t>& payload);

/// "a,b,c" <-> {"a", "b", "c"}.
std::vector<std::string> SplitNames(std::string_view s);
std::string JoinNames(const std::vector<std::string>& names);

/// Controller version as the 'v' reply gives it.
struct ControllerVersion {
  uint32_t major = 0, minor = 0, bugfix = 0, build = 0;
  std::string ToString() const;
};

}  // namespace kittwin::real::rtde
