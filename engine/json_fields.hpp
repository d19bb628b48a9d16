#pragma once
// Reads the fields of a JSON object from a file a user wrote (a task file),
// checking each one: a wrong field throws JsonFieldError naming its JSON path
// ("lasers[1].angle_degrees: not a number"), and refuse_unknown() refuses any
// key that was never asked for, so a misspelt field is not silently ignored.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace serene {

struct JsonFieldError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

class JsonFields {
 public:
  // `path` names `value` in messages ("" for the document itself).
  JsonFields(const nlohmann::json& value, std::string path);

  bool has(const std::string& key) const { return value_->contains(key); }
  // A finite number in [low, high] (in (low, high] when low_open).
  double number(const std::string& key, double low, double high, bool low_open = false);
  std::string text(const std::string& key);
  JsonFields object(const std::string& key);
  // An array of between min_items and max_items objects.
  std::vector<JsonFields> objects(const std::string& key, std::size_t min_items, std::size_t max_items);
  // Throws for the first key none of the calls above asked for.
  void refuse_unknown() const;

 private:
  std::string path_of(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const nlohmann::json& field(const std::string& key);

  const nlohmann::json* value_;
  std::string path_;
  std::set<std::string> asked_;
};

}  // namespace serene
