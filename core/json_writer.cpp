#include "core/json_writer.h"

#include <cmath>
#include <cstdio>

namespace nlgran {

void JsonWriter::key(const std::string& k) {
  if (!first_.empty()) {
    if (!first_.back()) out_ += ",";
    first_.back() = false;
    out_ += "\n" + std::string(std::size_t(2 * depth_), ' ');
  }
  if (!k.empty()) out_ += quote(k) + ": ";
}

std::string JsonWriter::quote(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\', q += c;
    else if (c == '\n') q += "\\n";
    else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      q += buf;
    } else q += c;
  }
  return q + "\"";
}

std::string JsonWriter::number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

JsonWriter& JsonWriter::begin_object(const std::string& k) {
  key(k);
  out_ += "{";
  first_.push_back(true);
  ++depth_;
  return *this;
}

JsonWriter& JsonWriter::begin_array(const std::string& k) {
  key(k);
  out_ += "[";
  first_.push_back(true);
  ++depth_;
  return *this;
}

JsonWriter& JsonWriter::end_object() { return close('}'); }
JsonWriter& JsonWriter::end_array() { return close(']'); }

JsonWriter& JsonWriter::close(char bracket) {
  --depth_;
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) out_ += "\n" + std::string(std::size_t(2 * depth_), ' ');
  out_ += bracket;
  return *this;
}

JsonWriter& JsonWriter::value(const std::string& k, double v) {
  key(k);
  out_ += number(v);
  return *this;
}
JsonWriter& JsonWriter::value(const std::string& k, const std::string& v) {
  key(k);
  out_ += quote(v);
  return *this;
}
JsonWriter& JsonWriter::value(const std::string& k, long long v) {
  key(k);
  out_ += std::to_string(v);
  return *this;
}
JsonWriter& JsonWriter::flag(const std::string& k, bool v) {
  key(k);
  out_ += v ? "true" : "false";
  return *this;
}
JsonWriter& JsonWriter::array(const std::string& k, const std::vector<double>& v) {
  key(k);
  out_ += "[";
  for (std::size_t i = 0; i < v.size(); ++i) out_ += (i ? ", " : "") + number(v[i]);
  out_ += "]";
  return *this;
}

}  // namespace nlgran
