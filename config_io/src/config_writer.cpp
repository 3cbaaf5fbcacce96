#include "aimpc/config/config_writer.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace aimpc::config {
namespace {

struct Segment {
  std::string_view key;
  int index = -1;  // list item index, -1 = none
};

[[noreturn]] void fail(std::string_view key_path, const std::string& what) {
  throw std::invalid_argument("ConfigWriter: '" + std::string(key_path) + "': " + what);
}

std::vector<Segment> parsePath(std::string_view key_path) {
  std::vector<Segment> segments;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key_path.find('.', start);
    std::string_view part =
        key_path.substr(start, dot == std::string_view::npos ? dot : dot - start);
    Segment segment;
    const std::size_t open = part.find('[');
    if (open != std::string_view::npos) {
      const std::string_view digits = part.substr(open + 1, part.size() - open - 2);
      int index = -1;
      const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
      if (part.back() != ']' || digits.empty() || ec != std::errc() ||
          end != digits.data() + digits.size() || index < 0)
        fail(key_path, "malformed list index");
      segment.index = index;
      part = part.substr(0, open);
    }
    if (part.empty() || part.find_first_of("[]") != std::string_view::npos)
      fail(key_path, "malformed key path");
    segment.key = part;
    segments.push_back(segment);
    if (dot == std::string_view::npos) return segments;
    start = dot + 1;
  }
}

std::string doubleQuoted(std::string_view text) {
  YAML::Emitter emitter;
  emitter << YAML::DoubleQuoted << std::string(text);
  return emitter.c_str();
}

std::string renderKey(const std::string& key) {
  YAML::Emitter emitter;
  emitter << key;
  return emitter.c_str();
}

std::string pad(int indent) {
  return std::string(static_cast<std::size_t>(indent), ' ');
}

}  // namespace

std::string formatNumber(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  std::string text(buffer, result.ptr);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

ConfigWriter::Node& ConfigWriter::at(std::string_view key_path, Node::Kind kind) {
  static constexpr const char* kNames[] = {"map", "list", "value"};
  const std::vector<Segment> segments = parsePath(key_path);
  Node* node = &root_;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const Segment& segment = segments[s];
    const bool last = s + 1 == segments.size();
    if (last && segment.index >= 0 && kind != Node::Kind::kMap)
      fail(key_path, "list items must be maps");
    const Node::Kind want = segment.index >= 0 ? Node::Kind::kList : last ? kind : Node::Kind::kMap;
    std::size_t i = 0;
    while (i < node->keys.size() && node->keys[i] != segment.key)
      ++i;
    if (i == node->keys.size()) {
      node->keys.emplace_back(segment.key);
      node->children.push_back(Node{.kind = want});
    }
    node = &node->children[i];
    if (node->kind != want)
      fail(key_path, std::string("is already a ") + kNames[static_cast<int>(node->kind)]);
    if (segment.index >= 0) {
      for (const Node& item : node->children)
        if (item.kind != Node::Kind::kMap) fail(key_path, "is already a list of values");
      if (node->children.size() <= static_cast<std::size_t>(segment.index))
        node->children.resize(static_cast<std::size_t>(segment.index) + 1);
      node = &node->children[static_cast<std::size_t>(segment.index)];
    }
  }
  return *node;
}

void ConfigWriter::setScalar(std::string_view key_path, std::string text) {
  at(key_path, Node::Kind::kScalar).text = std::move(text);
}

void ConfigWriter::setScalarList(std::string_view key_path, std::vector<std::string> texts) {
  Node& list = at(key_path, Node::Kind::kList);
  for (const Node& item : list.children)
    if (item.kind != Node::Kind::kScalar) fail(key_path, "is already a list of maps");
  list.children.clear();
  for (std::string& text : texts)
    list.children.push_back(Node{.kind = Node::Kind::kScalar, .text = std::move(text)});
}

void ConfigWriter::setNumber(std::string_view key_path, double value) {
  setScalar(key_path, formatNumber(value));
}

void ConfigWriter::setInteger(std::string_view key_path, long long value) {
  setScalar(key_path, std::to_string(value));
}

void ConfigWriter::setBoolean(std::string_view key_path, bool value) {
  setScalar(key_path, value ? "true" : "false");
}

void ConfigWriter::setString(std::string_view key_path, std::string_view value) {
  setScalar(key_path, doubleQuoted(value));
}

void ConfigWriter::setNumbers(std::string_view key_path, const std::vector<double>& values) {
  std::vector<std::string> texts;
  for (double value : values)
    texts.push_back(formatNumber(value));
  setScalarList(key_path, std::move(texts));
}

void ConfigWriter::setStrings(std::string_view key_path, const std::vector<std::string>& values) {
  std::vector<std::string> texts;
  for (const std::string& value : values)
    texts.push_back(doubleQuoted(value));
  setScalarList(key_path, std::move(texts));
}

void ConfigWriter::setMap(std::string_view key_path) {
  at(key_path, Node::Kind::kMap);
}

void ConfigWriter::setList(std::string_view key_path, int size) {
  Node& list = at(key_path, Node::Kind::kList);
  for (const Node& item : list.children)
    if (item.kind != Node::Kind::kMap) fail(key_path, "is already a list of values");
  if (size > 0 && list.children.size() < static_cast<std::size_t>(size))
    list.children.resize(static_cast<std::size_t>(size));
}

std::string ConfigWriter::toYaml() const {
  struct Emit {
    static void map(const Node& node, int indent, std::string& out) {
      for (std::size_t i = 0; i < node.keys.size(); ++i) {
        out += pad(indent) + renderKey(node.keys[i]) + ":";
        value(node.children[i], indent, out);
      }
    }
    static void value(const Node& node, int indent, std::string& out) {
      switch (node.kind) {
        case Node::Kind::kScalar:
          out += " " + node.text + "\n";
          return;
        case Node::Kind::kMap:
          if (node.keys.empty()) {
            out += " {}\n";
          } else {
            out += "\n";
            map(node, indent + 2, out);
          }
          return;
        case Node::Kind::kList:
          if (node.children.empty()) {
            out += " []\n";
          } else if (node.children.front().kind == Node::Kind::kScalar) {
            out += " [";
            for (std::size_t i = 0; i < node.children.size(); ++i)
              out += (i ? ", " : "") + node.children[i].text;
            out += "]\n";
          } else {
            out += "\n";
            for (const Node& item : node.children) {
              if (item.keys.empty()) {
                out += pad(indent + 2) + "- {}\n";
                continue;
              }
              std::string body;
              map(item, indent + 4, body);  // first line's indent becomes the "- " marker
              out += pad(indent + 2) + "- " + body.substr(static_cast<std::size_t>(indent) + 4);
            }
          }
          return;
      }
    }
  };
  if (root_.keys.empty()) return "{}\n";
  std::string out;
  Emit::map(root_, 0, out);
  return out;
}

}  // namespace aimpc::config
