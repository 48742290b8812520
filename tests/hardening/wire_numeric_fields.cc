#include "tests/hardening/wire_numeric_fields.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace handpick::hardening {
namespace {

constexpr std::uint32_t OpType(std::uint32_t op) { return (op & DDS_OP_TYPE_MASK) >> 16; }
constexpr std::uint32_t OpSubtype(std::uint32_t op) { return (op & DDS_OP_SUBTYPE_MASK) >> 8; }

std::size_t PrimitiveSize(std::uint32_t type) {
  switch (type) {
    case DDS_OP_VAL_2BY:
      return 2;
    case DDS_OP_VAL_4BY:
      return 4;
    case DDS_OP_VAL_8BY:
      return 8;
    default:
      return 0;
  }
}

NumericField FieldOf(std::uint32_t op, std::size_t size, std::size_t offset) {
  const NumberKind kind = (op & DDS_OP_FLAG_FP)    ? NumberKind::kFloat
                          : (op & DDS_OP_FLAG_SGN) ? NumberKind::kSigned
                                                   : NumberKind::kUnsigned;
  return {offset, size, kind};
}

void Walk(const std::uint32_t* ops, std::size_t base, std::vector<NumericField>* out);

// An array member at ops[0]: primitives are fields; arrays of structs are walked per element.
std::size_t WalkArray(const std::uint32_t* ops, std::size_t base, std::vector<NumericField>* out) {
  const std::size_t offset = base + ops[1];
  const std::uint32_t count = ops[2];
  const std::uint32_t element = OpSubtype(ops[0]);
  if (const std::size_t size = PrimitiveSize(element); size > 0) {
    for (std::uint32_t i = 0; i < count; ++i)
      out->push_back(FieldOf(ops[0], size, offset + i * size));
    return 3;
  }
  if (element == DDS_OP_VAL_STU || element == DDS_OP_VAL_EXT) {
    const std::uint32_t jump = ops[3] & 0xFFFFu;
    const std::uint32_t element_size = ops[4];
    for (std::uint32_t i = 0; i < count; ++i) Walk(ops + jump, offset + i * element_size, out);
    return 5;
  }
  if (element == DDS_OP_VAL_BLN || element == DDS_OP_VAL_1BY) return 3;
  if (element == DDS_OP_VAL_BST || element == DDS_OP_VAL_ENU) return 4;
  throw std::invalid_argument("array of op type " + std::to_string(element) + " not handled");
}

// Adds the fields of the struct whose program starts at `ops`, placed at `base` in the sample.
void Walk(const std::uint32_t* ops, std::size_t base, std::vector<NumericField>* out) {
  for (std::size_t i = 0; ops[i] != DDS_OP_RTS;) {
    const std::uint32_t op = ops[i];
    if ((op & DDS_OP_MASK) != DDS_OP_ADR) {
      throw std::invalid_argument("op " + std::to_string(op) + " is not a member (ADR)");
    }
    const std::uint32_t type = OpType(op);
    if (const std::size_t size = PrimitiveSize(type); size > 0) {
      out->push_back(FieldOf(op, size, base + ops[i + 1]));
      i += 2;
    } else if (type == DDS_OP_VAL_BLN || type == DDS_OP_VAL_1BY) {
      i += 2;
    } else if (type == DDS_OP_VAL_BST || type == DDS_OP_VAL_ENU) {
      i += 3;
    } else if (type == DDS_OP_VAL_EXT) {
      Walk(ops + i + (ops[i + 2] & 0xFFFFu), base + ops[i + 1], out);
      i += 3;
    } else if (type == DDS_OP_VAL_ARR) {
      i += WalkArray(ops + i, base, out);
    } else if (type == DDS_OP_VAL_BSQ && OpSubtype(op) == DDS_OP_VAL_1BY) {
      i += 3;  // bounded octets (CameraFrame.data): on the heap, no number of the struct
    } else {
      throw std::invalid_argument("member op type " + std::to_string(type) + " not handled");
    }
  }
}

}  // namespace

std::vector<NumericField> NumericFieldsOf(const dds_topic_descriptor_t& type) {
  std::vector<NumericField> fields;
  Walk(type.m_ops, 0, &fields);
  return fields;
}

std::vector<BadValue> BadValuesFor(NumberKind kind) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  constexpr auto kMaxSigned = std::numeric_limits<std::int64_t>::max();
  constexpr auto kMinSigned = std::numeric_limits<std::int64_t>::min();
  constexpr auto kMaxUnsigned = std::numeric_limits<std::uint64_t>::max();
  switch (kind) {
    case NumberKind::kFloat:
      return {{"NaN", kNaN, 0, 0},
              {"+inf", kInf, 0, 0},
              {"-inf", -kInf, 0, 0},
              {"huge", 1e300, 0, 0},
              {"huge negative", -1e300, 0, 0}};
    case NumberKind::kSigned:
      return {{"huge", 0, kMaxSigned, 0}, {"most negative", 0, kMinSigned, 0}, {"-1", 0, -1, 0}};
    case NumberKind::kUnsigned:
      return {{"huge (= -1 on the wire)", 0, 0, kMaxUnsigned}};
  }
  return {};
}

void WriteBadValue(void* sample, const NumericField& field, const BadValue& value) {
  auto* at = static_cast<unsigned char*>(sample) + field.offset;
  if (field.kind == NumberKind::kFloat) {
    if (field.size == 8) std::memcpy(at, &value.as_float, 8);
    const auto narrow = static_cast<float>(value.as_float);
    if (field.size == 4) std::memcpy(at, &narrow, 4);
    return;
  }
  // Little-endian host: the low `size` bytes hold the value; a signed extreme is first
  // clamped to the field's width so it stays an extreme (not -1) in a narrower field.
  std::uint64_t bits = value.as_unsigned;
  if (field.kind == NumberKind::kSigned) {
    const int width_bits = static_cast<int>(field.size * 8);
    const std::int64_t high = width_bits == 64 ? std::numeric_limits<std::int64_t>::max()
                                               : (std::int64_t{1} << (width_bits - 1)) - 1;
    bits = static_cast<std::uint64_t>(std::clamp(value.as_signed, -high - 1, high));
  }
  std::memcpy(at, &bits, field.size);
}

std::string KindName(const NumericField& field) {
  const char* prefix = field.kind == NumberKind::kFloat    ? "float"
                       : field.kind == NumberKind::kSigned ? "int"
                                                           : "uint";
  return prefix + std::to_string(field.size * 8);
}

}  // namespace handpick::hardening
