#pragma once

#include <initializer_list>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace lookout {

// Strict reading of YAML maps for configuration files: every error names the file and the
// dotted key path ("scenario.yaml: rig.camera.hfov_deg: must be in (0, 180), got 190").
class YamlFields {
 public:
  YamlFields(const YAML::Node& node, std::string file, std::string path);

  // Throws when the map holds a key that is not in `known`.
  void RejectUnknown(std::initializer_list<const char*> known) const;
  bool Has(const char* key) const;

  double Double(const char* key) const;  // required
  double Double(const char* key, double fallback) const;
  // Optional, checked to lie in [min, max].
  double DoubleIn(const char* key, double fallback, double min, double max) const;
  int Int(const char* key, int fallback, int min, int max) const;
  std::string String(const char* key) const;
  std::string String(const char* key, const std::string& fallback) const;
  std::vector<double> Doubles(const char* key, size_t count) const;  // required, exact length
  YamlFields Map(const char* key) const;                             // required sub-map
  YamlFields MapOrEmpty(const char* key) const;
  std::vector<YamlFields> List(const char* key) const;  // optional list of maps

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const;
  const YAML::Node& node() const { return node_; }
  const std::string& file() const { return file_; }

 private:
  std::string KeyPath(const std::string& key) const;
  YAML::Node node_;
  std::string file_;
  std::string path_;
};

// The whole of a text file; throws lookout::Error "PATH: <what> not found or not readable".
std::string ReadTextFile(const std::string& path, const std::string& what);

// Parses YAML text; throws lookout::Error naming `file_label` and the line on a syntax error.
YAML::Node ParseYamlText(const std::string& text, const std::string& file_label);

// Loads a YAML file; throws lookout::Error naming the file on a missing file or a syntax error.
YAML::Node LoadYamlFile(const std::string& path);

}  // namespace lookout
