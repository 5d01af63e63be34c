// SPDX-License-Identifier: MIT
// The scanner mirrors tinyxml2's reading where it matters for the tree: whitespace that
// runs up to markup is no node; a text node is everything from the end of the previous
// node to the next '<'; GetText skips comments; lines count '\n'.
#include "formats/xml_scan.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "formats/text_numbers.h"

namespace graspkit::formats {
namespace {

constexpr size_t kMaxDepth = 64;  // tinyxml2 stops at 100; deeper files take its path

// Character classes by table: one load per byte in the scanner's inner loops.
enum CharClass : uint8_t { kSpace = 1, kNameStart = 2, kNameChar = 4 };
constexpr std::array<uint8_t, 256> kClasses = [] {
  std::array<uint8_t, 256> classes{};
  for (char c : {' ', '\t', '\n', '\r'}) classes[static_cast<uint8_t>(c)] = kSpace;
  for (int c = 0; c < 256; ++c) {
    const bool letter = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == ':';
    const bool other = (c >= '0' && c <= '9') || c == '.' || c == '-';
    if (letter) classes[c] |= kNameStart | kNameChar;
    if (other) classes[c] |= kNameChar;
  }
  return classes;
}();
bool Is(char c, CharClass kind) { return (kClasses[static_cast<uint8_t>(c)] & kind) != 0; }
bool IsSpace(char c) { return Is(c, kSpace); }
bool IsNameStart(char c) { return Is(c, kNameStart); }
bool IsNameChar(char c) { return Is(c, kNameChar); }

// Bytes tinyxml2 treats in ways the scanner does not follow: NUL ends its input, '\v' and
// '\f' are whitespace to it but not to Trim, a lone CR is a line end it does not count.
bool HasUnusualBytes(std::string_view bytes) {
  for (char c : {'\0', '\v', '\f'})  // one memchr each: far faster than a loop testing every byte
    if (bytes.find(c) != std::string_view::npos) return true;
  for (size_t cr = bytes.find('\r'); cr != std::string_view::npos; cr = bytes.find('\r', cr + 1))
    if (cr + 1 == bytes.size() || bytes[cr + 1] != '\n') return true;
  return false;
}

// Whether `raw` needs Decode: a CR, or with `entities` an '&'.
bool NeedsDecoding(std::string_view raw, bool entities) {
  for (char c : raw)
    if (c == '\r' || (c == '&' && entities)) return true;
  return false;
}

void AppendUtf8(uint32_t code, std::string& out) {
  if (code < 0x80) {
    out += static_cast<char>(code);
  } else if (code < 0x800) {
    out += static_cast<char>(0xC0 | (code >> 6));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else if (code < 0x10000) {
    out += static_cast<char>(0xE0 | (code >> 12));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (code >> 18));
    out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  }
}

// "&#65;" or "&#x41;" at the start of `text`: its length, and the code point in `code`;
// 0 when it is none the scanner takes (tinyxml2 reads some others in its own way).
size_t CharacterReference(std::string_view text, uint32_t& code) {
  const bool hex = text.size() > 2 && text[2] == 'x';
  size_t i = hex ? 3 : 2;
  const size_t first_digit = i;
  code = 0;
  for (; i < text.size() && i - first_digit < (hex ? 6u : 7u); ++i) {
    const char c = text[i];
    uint32_t digit = 0;
    if (c >= '0' && c <= '9') digit = static_cast<uint32_t>(c - '0');
    else if (hex && c >= 'a' && c <= 'f') digit = static_cast<uint32_t>(c - 'a' + 10);
    else if (hex && c >= 'A' && c <= 'F') digit = static_cast<uint32_t>(c - 'A' + 10);
    else break;
    code = code * (hex ? 16 : 10) + digit;
  }
  if (i == first_digit || i >= text.size() || text[i] != ';') return 0;
  if (code == 0 || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;
  return i + 1;
}

// Text or an attribute value as tinyxml2 gives it: CRLF -> LF and, with `entities`,
// entities decoded. False when it holds an entity the scanner does not take.
bool Decode(std::string_view raw, bool entities, std::string& out) {
  static constexpr std::pair<std::string_view, char> kNamed[] = {
      {"&quot;", '"'}, {"&amp;", '&'}, {"&apos;", '\''}, {"&lt;", '<'}, {"&gt;", '>'}};
  out.reserve(raw.size());
  for (size_t i = 0; i < raw.size();) {
    if (raw[i] == '\r') {  // always followed by '\n' (HasUnusualBytes)
      ++i;
    } else if (raw[i] == '&' && entities) {
      const std::string_view rest = raw.substr(i);
      size_t length = 0;
      if (rest.size() > 1 && rest[1] == '#') {
        uint32_t code = 0;
        length = CharacterReference(rest, code);
        if (length) AppendUtf8(code, out);
      } else {
        for (const auto& [entity, value] : kNamed) {
          if (rest.substr(0, entity.size()) != entity) continue;
          out += value;
          length = entity.size();
          break;
        }
      }
      if (length == 0) return false;
      i += length;
    } else {
      out += raw[i++];
    }
  }
  return true;
}

class Scanner {
 public:
  explicit Scanner(std::string_view bytes) : p_(bytes.data()), end_(bytes.data() + bytes.size()) {
    // One allocation: a file has fewer elements than '<'s.
    xml_.elements.reserve(static_cast<size_t>(std::count(bytes.begin(), bytes.end(), '<')));
    open_.reserve(8);
  }

  std::optional<XmlElements> Run() {
    SkipSpace();
    if (Starts("\xEF\xBB\xBF")) p_ += 3;
    if (!Prolog() || !Element()) return std::nullopt;
    while (!open_.empty())
      if (!Content()) return std::nullopt;
    if (!Epilog()) return std::nullopt;
    return std::move(xml_);
  }

 private:
  struct Open {
    int32_t index;
    int32_t last_child = -1;
    bool text_seen = false;  // a child other than a comment came: GetText is settled
  };

  template <size_t N>
  bool Starts(const char (&s)[N]) const {  // N - 1 known here: the compare is inlined
    return static_cast<size_t>(end_ - p_) >= N - 1 && std::memcmp(p_, s, N - 1) == 0;
  }
  void CountLines(const char* from, const char* to) { line_ += static_cast<int>(std::count(from, to, '\n')); }
  // The loops below step a local pointer: bytes read through a char* may alias p_, which
  // would otherwise be stored back to memory at every byte.
  void SkipSpace() {
    const char* p = p_;
    while (p < end_ && IsSpace(*p)) ++p;
    CountLines(p_, p);
    p_ = p;
  }
  // Moves past the next `close` after `open_length` bytes; its content in `inside`.
  bool SkipPast(size_t open_length, std::string_view close, std::string_view* inside = nullptr) {
    const std::string_view rest(p_ + open_length, static_cast<size_t>(end_ - p_) - open_length);
    const size_t found = rest.find(close);
    if (found == std::string_view::npos) return false;
    if (inside) *inside = rest.substr(0, found);
    CountLines(rest.data(), rest.data() + found);
    p_ = rest.data() + found + close.size();
    return true;
  }
  std::string_view Name() {
    const char* const start = p_;
    if (start == end_ || !IsNameStart(*start)) return {};
    const char* p = start + 1;
    while (p < end_ && IsNameChar(*p)) ++p;
    p_ = p;
    return {start, static_cast<size_t>(p - start)};
  }
  // `raw` as tinyxml2 stores it: a view of the bytes unless something needs decoding.
  bool Value(std::string_view raw, bool entities, std::string_view& value) {
    if (!NeedsDecoding(raw, entities)) {
      value = raw;
      return true;
    }
    std::string decoded;
    if (!Decode(raw, entities, decoded)) return false;
    value = xml_.Keep(std::move(decoded));
    return true;
  }
  void SetText(std::string_view text) {
    Open& open = open_.back();
    if (open.text_seen) return;
    open.text_seen = true;
    xml_.elements[static_cast<size_t>(open.index)].text = Trim(text);
  }

  // Declarations and comments before the root; stops at the root's '<'.
  bool Prolog() {
    for (bool only_declarations = true;;) {
      SkipSpace();
      if (Starts("<?")) {
        if (!only_declarations || !SkipPast(2, "?>")) return false;
      } else if (Starts("<!--")) {
        if (!SkipPast(4, "-->")) return false;
        only_declarations = false;
      } else {
        return Starts("<") && !Starts("<!");
      }
    }
  }

  // A start tag at '<' (an empty element or one left open).
  bool Element() {
    ++p_;
    const std::string_view name = Name();
    if (name.empty()) return false;
    const auto index = static_cast<int32_t>(xml_.elements.size());
    XmlElement& element = xml_.elements.emplace_back();
    element.name = name;
    element.line = line_;
    element.first_attribute = static_cast<uint32_t>(xml_.attributes.size());
    if (!open_.empty()) {
      Open& parent = open_.back();
      parent.text_seen = true;
      (parent.last_child < 0 ? xml_.elements[static_cast<size_t>(parent.index)].first_child
                             : xml_.elements[static_cast<size_t>(parent.last_child)].next_sibling) = index;
      parent.last_child = index;
    }
    for (;;) {
      SkipSpace();
      if (p_ == end_) return false;
      if (*p_ == '>') {
        ++p_;
        if (open_.size() == kMaxDepth) return false;
        open_.push_back({index});
        return true;
      }
      if (Starts("/>")) {
        p_ += 2;
        return true;
      }
      if (!Attribute(index)) return false;
    }
  }

  bool Attribute(int32_t element_index) {
    XmlAttribute attribute;
    attribute.name = Name();
    if (attribute.name.empty()) return false;
    SkipSpace();
    if (p_ == end_ || *p_ != '=') return false;
    ++p_;
    SkipSpace();
    if (p_ == end_ || (*p_ != '"' && *p_ != '\'')) return false;
    const char quote[] = {*p_, '\0'};
    std::string_view raw;
    if (!SkipPast(1, quote, &raw) || !Value(raw, /*entities=*/true, attribute.value)) return false;
    XmlElement& element = xml_.elements[static_cast<size_t>(element_index)];
    for (const XmlAttribute& other : xml_.Attributes(element))
      if (other.name == attribute.name) return false;  // tinyxml2 rejects the file
    xml_.attributes.push_back(attribute);
    ++element.attribute_count;
    return true;
  }

  // One node inside the innermost open element.
  bool Content() {
    const char* node_start = p_;
    SkipSpace();
    if (p_ == end_) return false;
    if (*p_ != '<') {  // text runs from the end of the previous node, whitespace included
      const char* lt = static_cast<const char*>(std::memchr(p_, '<', static_cast<size_t>(end_ - p_)));
      if (!lt) return false;
      CountLines(p_, lt);
      const std::string_view raw(node_start, static_cast<size_t>(lt - node_start));
      p_ = lt;
      if (open_.back().text_seen) return true;  // no reader sees later text nodes
      std::string_view text;
      if (!Value(raw, /*entities=*/true, text)) return false;
      SetText(text);
      return true;
    }
    if (Starts("</")) {
      p_ += 2;
      const std::string_view name = Name();
      if (name.empty() || name != xml_.elements[static_cast<size_t>(open_.back().index)].name) return false;
      SkipSpace();
      if (p_ == end_ || *p_ != '>') return false;
      ++p_;
      open_.pop_back();
      return true;
    }
    if (Starts("<!--")) return SkipPast(4, "-->");
    if (Starts("<![CDATA[")) {
      std::string_view raw, text;
      if (!SkipPast(9, "]]>", &raw) || !Value(raw, /*entities=*/false, text)) return false;
      SetText(text);
      return true;
    }
    if (Starts("<!") || Starts("<?")) return false;
    return Element();
  }

  // Only whitespace and comments after the root.
  bool Epilog() {
    for (SkipSpace(); p_ < end_; SkipSpace())
      if (!Starts("<!--") || !SkipPast(4, "-->")) return false;
    return true;
  }

  const char* p_;
  const char* const end_;
  int line_ = 1;
  XmlElements xml_;
  std::vector<Open> open_;
};

}  // namespace

std::optional<XmlElements> ScanXml(std::string_view bytes) {
  if (HasUnusualBytes(bytes)) return std::nullopt;
  return Scanner(bytes).Run();
}

}  // namespace graspkit::formats
