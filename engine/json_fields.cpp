#include "engine/json_fields.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>

namespace serene {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& problem) {
  throw JsonFieldError((path.empty() ? std::string("the document") : path) + ": " + problem);
}

// A whole number as one; otherwise the fewest significant digits that read
// back as v. strtod, not stod: near the limits a rounded text overflows
// (2e+308) or reads back subnormal (1e-310), where stod throws.
std::string shortest(double v) {
  if (v == std::trunc(v) && std::fabs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  for (int digits = 1;; ++digits) {
    std::ostringstream text;
    text.precision(digits);
    text << v;
    if (digits == 17 || std::strtod(text.str().c_str(), nullptr) == v) return text.str();
  }
}

}  // namespace

JsonFields::JsonFields(const nlohmann::json& value, std::string path) : value_(&value), path_(std::move(path)) {
  if (!value.is_object()) fail(path_, "not an object");
}

const nlohmann::json& JsonFields::field(const std::string& key) {
  asked_.insert(key);
  const auto found = value_->find(key);
  if (found == value_->end()) fail(path_of(key), "missing");
  return *found;
}

double JsonFields::number(const std::string& key, double low, double high, bool low_open) {
  const nlohmann::json& value = field(key);
  if (!value.is_number()) fail(path_of(key), "not a number");
  const double v = value.get<double>();
  if (!std::isfinite(v)) fail(path_of(key), "not finite");
  if (v < low || (low_open && v == low) || v > high)
    fail(path_of(key), "must be in " + std::string(low_open ? "(" : "[") + shortest(low) + ", " + shortest(high) +
                           "], got " + shortest(v));
  return v;
}

std::string JsonFields::text(const std::string& key) {
  const nlohmann::json& value = field(key);
  if (!value.is_string()) fail(path_of(key), "not a string");
  return value.get<std::string>();
}

JsonFields JsonFields::object(const std::string& key) { return JsonFields(field(key), path_of(key)); }

std::vector<JsonFields> JsonFields::objects(const std::string& key, std::size_t min_items, std::size_t max_items) {
  const nlohmann::json& value = field(key);
  if (!value.is_array()) fail(path_of(key), "not an array");
  if (value.size() < min_items || value.size() > max_items)
    fail(path_of(key), "must have " + std::to_string(min_items) + " to " + std::to_string(max_items) +
                           " items, got " + std::to_string(value.size()));
  std::vector<JsonFields> items;
  for (std::size_t i = 0; i < value.size(); ++i) items.emplace_back(value[i], path_of(key) + "[" + std::to_string(i) + "]");
  return items;
}

void JsonFields::refuse_unknown() const {
  for (const auto& item : value_->items())
    if (!asked_.count(item.key())) fail(path_of(item.key()), "unknown field");
}

}  // namespace serene
