#include "real/rtde_protocol.h"

#include <cstring>

#include "common/error.h"

namespace kittwin::real::rtde {

namespace {
struct TypeName {
  DataType type;
  const char* name;
  size_t size;
};
constexpr TypeName kTypes[] = {
    {DataType::kBool, "BOOL", 1},
    {DataType::kUint8, "UINT8", 1},
    {DataType::kUint32, "UINT32", 4},
    {DataType::kUint64, "UINT64", 8},
    {DataType::kInt32, "INT32", 4},
    {DataType::kDouble, "DOUBLE", 8},
    {DataType::kVector3d, "VECTOR3D", 24},
    {DataType::kVector6d, "VECTOR6D", 48},
    {DataType::kVector6Int32, "VECTOR6INT32", 24},
    {DataType::kVector6Uint32, "VECTOR6UINT32", 24},
};
}  // namespace

std::optional<DataType> ParseDataType(std::string_view name) {
  for (const auto& t : kTypes)
    if (name == t.name) return t.type;
  return std::nullopt;
}

const char* ToString(DataType type) {
  for (const auto& t : kTypes)
    if (t.type == type) return t.name;
  return "?";
}

size_t SizeOf(DataType type) {
  for (const auto& t : kTypes)
    if (t.type == type) return t.size;
  return 0;
}

Value ZeroValue(DataType type) {
  switch (type) {
    case DataType::kBool:
      return false;
    case DataType::kUint8:
      return uint8_t{0};
    case DataType::kUint32:
      return uint32_t{0};
    case DataType::kUint64:
      return uint64_t{0};
    case DataType::kInt32:
      return int32_t{0};
    case DataType::kDouble:
      return 0.0;
    case DataType::kVector3d:
      return std::array<double, 3>{};
    case DataType::kVector6d:
      return std::array<double, 6>{};
    case DataType::kVector6Int32:
      return std::array<int32_t, 6>{};
    case DataType::kVector6Uint32:
      return std::array<uint32_t, 6>{};
  }
  return 0.0;
}

double AsDouble(const Value& v) {
  return std::visit(
      [](const auto& x) -> double {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_arithmetic_v<T>) {
          return static_cast<double>(x);
        } else {
          return static_cast<double>(x[0]);
        }
      },
      v);
}

void Writer::U16(uint16_t v) {
  U8(static_cast<uint8_t>(v >> 8));
  U8(static_cast<uint8_t>(v));
}
void Writer::U32(uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) U8(static_cast<uint8_t>(v >> s));
}
void Writer::U64(uint64_t v) {
  for (int s = 56; s >= 0; s -= 8) U8(static_cast<uint8_t>(v >> s));
}
void Writer::F64(double v) {
  uint64_t bits;
  std::memcpy(&bits, &v, sizeof(bits));
  U64(bits);
}

void Writer::Put(DataType type, const Value& v) {
  switch (type) {
    case DataType::kBool:
      if (auto p = std::get_if<bool>(&v)) return U8(*p ? 1 : 0);
      break;
    case DataType::kUint8:
      if (auto p = std::get_if<uint8_t>(&v)) return U8(*p);
      break;
    case DataType::kUint32:
      if (auto p = std::get_if<uint32_t>(&v)) return U32(*p);
      break;
    case DataType::kUint64:
      if (auto p = std::get_if<uint64_t>(&v)) return U64(*p);
      break;
    case DataType::kInt32:
      if (auto p = std::get_if<int32_t>(&v)) return I32(*p);
      break;
    case DataType::kDouble:
      if (auto p = std::get_if<double>(&v)) return F64(*p);
      break;
    case DataType::kVector3d:
      if (auto p = std::get_if<std::array<double, 3>>(&v)) {
        for (double x : *p) F64(x);
        return;
      }
      break;
    case DataType::kVector6d:
      if (auto p = std::get_if<std::array<double, 6>>(&v)) {
        for (double x : *p) F64(x);
        return;
      }
      break;
    case DataType::kVector6Int32:
      if (auto p = std::get_if<std::array<int32_t, 6>>(&v)) {
        for (int32_t x : *p) I32(x);
        return;
      }
      break;
    case DataType::kVector6Uint32:
      if (auto p = std::get_if<std::array<uint32_t, 6>>(&v)) {
        for (uint32_t x : *p) U32(x);
        return;
      }
      break;
  }
  throw RuntimeFailure(std::string("RTDE: value does not match field type ") + ToString(type));
}

void Reader::Need(size_t n) const {
  if (pos_ + n > size_) {
    throw RuntimeFailure("RTDE: package too short (need " + std::to_string(pos_ + n) +
                         " bytes, have " + std::to_string(size_) + ")");
  }
}
uint8_t Reader::U8() {
  Need(1);
  return data_[pos_++];
}
uint16_t Reader::U16() {
  Need(2);
  const uint16_t v = static_cast<uint16_t>((data_[pos_] << 8) | data_[pos_ + 1]);
  pos_ += 2;
  return v;
}
uint32_t Reader::U32() {
  Need(4);
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v = (v << 8) | data_[pos_ + i];
  pos_ += 4;
  return v;
}
uint64_t Reader::U64() {
  Need(8);
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | data_[pos_ + i];
  pos_ += 8;
  return v;
}
double Reader::F64() {
  const uint64_t bits = U64();
  double v;
  std::memcpy(&v, &bits, sizeof(v));
  return v;
}
std::string Reader::Bytes(size_t n) {
  Need(n);
  std::string s(reinterpret_cast<const char*>(data_ + pos_), n);
  pos_ += n;
  return s;
}

Value Reader::Get(DataType type) {
  switch (type) {
    case DataType::kBool:
      return U8() != 0;
    case DataType::kUint8:
      return U8();
    case DataType::kUint32:
      return U32();
    case DataType::kUint64:
      return U64();
    case DataType::kInt32:
      return I32();
    case DataType::kDouble:
      return F64();
    case DataType::kVector3d: {
      std::array<double, 3> a;
      for (auto& x : a) x = F64();
      return a;
    }
    case DataType::kVector6d: {
      std::array<double, 6> a;
      for (auto& x : a) x = F64();
      return a;
    }
    case DataType::kVector6Int32: {
      std::array<int32_t, 6> a;
      for (auto& x : a) x = I32();
      return a;
    }
    case DataType::kVector6Uint32: {
      std::array<uint32_t, 6> a;
      for (auto& x : a) x = U32();
      return a;
    }
  }
  return 0.0;
}

std::vector<uint8_t> Encode(PackageType type, const std::vector<uint8_t>& payload) {
  const size_t size = payload.size() + 3;
  if (size > 0xFFFF) throw RuntimeFailure("RTDE: package too large");
  std::vector<uint8_t> out;
  out.reserve(size);
  out.push_back(static_cast<uint8_t>(size >> 8));
  out.push_back(static_cast<uint8_t>(size));
  out.push_back(static_cast<uint8_t>(type));
  out.insert(out.end(), payload.begin(), payload.end());
  return out;
}

std::optional<Package> Framer::Pop() {
  if (buffer_.size() < 3) return std::nullopt;
  const size_t size = (static_cast<size_t>(buffer_[0]) << 8) | buffer_[1];
  if (size < 3) throw RuntimeFailure("RTDE: package header with size " + std::to_string(size));
  if (buffer_.size() < size) return std::nullopt;
  Package p{static_cast<PackageType>(buffer_[2]),
            std::vector<uint8_t>(buffer_.begin() + 3, buffer_.begin() + size)};
  buffer_.erase(buffer_.begin(), buffer_.begin() + size);
  return p;
}

std::vector<uint8_t> EncodeTextMessage(const TextMessage& m) {
  Writer w;
  w.U8(static_cast<uint8_t>(std::min<size_t>(m.message.size(), 255)));
  w.Raw(std::string_view(m.message).substr(0, 255));
  w.U8(static_cast<uint8_t>(std::min<size_t>(m.source.size(), 255)));
  w.Raw(std::string_view(m.source).substr(0, 255));
  w.U8(m.level);
  return w.bytes();
}

TextMessage DecodeTextMessage(const std::vector<uint8_t>& payload) {
  Reader r(payload);
  TextMessage m;
  m.message = r.Bytes(r.U8());
  m.source = r.Bytes(r.U8());
  m.level = r.U8();
  return m;
}

std::vector<std::string> SplitNames(std::string_view s) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= s.size()) {
    const size_t comma = s.find(',', start);
    const size_t end = comma == std::string_view::npos ? s.size() : comma;
    out.emplace_back(s.substr(start, end - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (out.size() == 1 && out[0].empty()) out.clear();
  return out;
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string s;
  for (size_t i = 0; i < names.size(); ++i) s += (i ? "," : "") + names[i];
  return s;
}

std::string ControllerVersion::ToString() const {
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(bugfix) + "." +
         std::to_string(build);
}

}  // namespace kittwin::real::rtde
