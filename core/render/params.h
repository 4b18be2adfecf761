// Named parameters: one table per object kind gives each parameter's name,
// type, default, range and the one-line description shown by
// `lantern render --help-params`, the C API and (later) the Blender panel.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "util/error.h"

namespace lantern {

enum class ParamType { Int = 0, Float = 1, String = 2, Bool = 3 };

struct ParamSpec {
  const char* name;
  ParamType type;
  std::string default_value;  // as text
  double min, max;            // numeric range (inclusive)
  std::string choices;        // strings: '|'-separated allowed values, or "" for any
  const char* description;
};

struct ParamValue {
  ParamType type = ParamType::Int;
  double number = 0;
  std::string text;
};

// A set of values checked against a table of specs.
class ParamSet {
 public:
  explicit ParamSet(const std::vector<ParamSpec>* specs) : specs_(specs) {}
  // Throws UnknownParameter / InvalidArgument naming the parameter.
  void set_number(const std::string& name, ParamType type, double value);
  void set_string(const std::string& name, const std::string& value);
  double number(const std::string& name) const;
  const std::string& text(const std::string& name) const;
  const ParamSpec& spec(const std::string& name) const;
  const std::vector<ParamSpec>& specs() const { return *specs_; }
  // All values (defaults included) as "name=value" lines, for image metadata.
  std::string describe() const;

 private:
  const std::vector<ParamSpec>* specs_;
  std::map<std::string, ParamValue> values_;
};

const std::vector<ParamSpec>& renderer_param_specs();

}  // namespace lantern
