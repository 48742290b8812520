// Every numeric field of a DDS type, found by walking the type's Cyclone serialisation program
// (the descriptor's ops), so a test that tries bad values in each cannot forget one; and the
// bad values worth trying for each kind of number.
#pragma once

#include <dds/dds.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace handpick::hardening {

enum class NumberKind : std::uint8_t { kFloat, kSigned, kUnsigned };

// One number inside a sample: where it is and how it is stored.
struct NumericField {
  std::size_t offset = 0;  // bytes from the start of the sample
  std::size_t size = 0;    // 2, 4 or 8 bytes
  NumberKind kind = NumberKind::kUnsigned;
};

// The numeric fields of `type` in declaration order (nested structs and arrays expanded).
// Throws std::invalid_argument naming the op when the type uses a construct not handled here.
std::vector<NumericField> NumericFieldsOf(const dds_topic_descriptor_t& type);

// A hostile value for a field and its label for test output ("NaN", "-inf", "huge", ...).
struct BadValue {
  const char* label;
  double as_float;
  std::int64_t as_signed;
  std::uint64_t as_unsigned;
};

// NaN, ±infinity, ±1e300 for floats; the extremes and -1 for signed integers; the maximum for
// unsigned ones (where -1 on the wire is that same bit pattern).
std::vector<BadValue> BadValuesFor(NumberKind kind);

// Writes `value` into the field at its offset in `sample`, in the field's own width.
void WriteBadValue(void* sample, const NumericField& field, const BadValue& value);

// "float64", "int64", "uint32" ...
std::string KindName(const NumericField& field);

}  // namespace handpick::hardening
