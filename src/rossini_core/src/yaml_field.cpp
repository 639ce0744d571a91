#include "rossini_core/yaml_field.h"

#include <filesystem>

namespace rossini_core {

DescriptionError::DescriptionError(const std::string& file, const std::string& key, const std::string& reason, int line,
                                   int column)
    : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) + ":" + std::to_string(column) : std::string()) +
                         ": " + (key.empty() ? "" : key + ": ") + reason),
      file_(file),
      key_(key),
      reason_(reason),
      line_(line),
      column_(column) {}

Field loadYamlFile(const std::string& path) {
  if (!std::filesystem::exists(path)) throw DescriptionError(path, "", "file does not exist");
  try {
    YAML::Node root = YAML::LoadFile(path);
    if (!root || !root.IsMap()) throw DescriptionError(path, "", "the document must be a mapping");
    return Field(root, path, "");
  } catch (const YAML::Exception& e) {
    throw DescriptionError(path, "", std::string("YAML syntax error: ") + e.what());
  }
}

}  // namespace rossini_core
