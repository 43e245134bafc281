#include "limits/YamlSubset.h"

#include <string_view>
#include <vector>

#include "limits/TextInput.h"

namespace visguide {

namespace {

// Why a line is outside the subset; the checker adds "<what>: line N: ".
struct OutsideSubset {
    std::string why;
};

bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isLetter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }

std::string_view trimmed(std::string_view s) {
    while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\r')) s.remove_suffix(1);
    return s;
}

std::string quoted(std::string_view s) {
    constexpr std::size_t kShown = 40;
    return "'" + std::string(s.substr(0, kShown)) + (s.size() > kShown ? "...'" : "'");
}

// One line's indentation and its text before any comment, trailing spaces gone. Refuses the
// characters OpenCV's reader mishandles: tabs, control characters, '%' (a directive) and, outside
// quotes, bytes of UTF-8 (all keys and plain words are ASCII).
struct LineText {
    int indent = 0;
    std::string_view body;
};

LineText splitLine(std::string_view raw, bool header_line) {
    if (!raw.empty() && raw.back() == '\r') raw.remove_suffix(1);
    LineText line;
    while (static_cast<std::size_t>(line.indent) < raw.size() && raw[line.indent] == ' ')
        ++line.indent;
    bool in_quotes = false;
    std::size_t end = raw.size();
    for (std::size_t i = line.indent; i < raw.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(raw[i]);
        if (c == '\t') throw OutsideSubset{"holds a tab (YAML indents with spaces)"};
        if (c < 0x20 || c == 0x7f) throw OutsideSubset{"holds a control character"};
        if (c == '%' && !header_line)
            throw OutsideSubset{"holds '%' outside the %YAML header and comments"};
        if (c >= 0x80 && !in_quotes)
            throw OutsideSubset{"holds a non-ASCII byte outside a quoted string"};
        if (c == '\\' && in_quotes) {
            ++i;  // the escaped character, checked by quotedLength
        } else if (c == '"') {
            in_quotes = !in_quotes;
        } else if (c == '#' && !in_quotes &&
                   (i == static_cast<std::size_t>(line.indent) || raw[i - 1] == ' ')) {
            end = i;
            break;
        }
    }
    // A comment may hold anything printable but a control character.
    for (std::size_t i = end; i < raw.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(raw[i]);
        if ((c < 0x20 && c != '\t') || c == 0x7f) throw OutsideSubset{"holds a control character"};
    }
    line.body = trimmed(raw.substr(line.indent, end - line.indent));
    return line;
}

bool isNumber(std::string_view s) {
    std::size_t i = 0;
    if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
    const std::string_view rest = s.substr(i);
    if (rest == ".Inf" || rest == ".inf" || rest == ".INF" || rest == ".NaN" || rest == ".Nan" ||
        rest == ".nan" || rest == ".NAN")
        return true;
    std::size_t digits = 0;
    while (i < s.size() && isDigit(s[i])) ++i, ++digits;
    if (i < s.size() && s[i] == '.') {
        ++i;
        while (i < s.size() && isDigit(s[i])) ++i, ++digits;
    }
    if (digits == 0) return false;
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
        std::size_t exponent_digits = 0;
        while (i < s.size() && isDigit(s[i])) ++i, ++exponent_digits;
        if (exponent_digits == 0) return false;
    }
    return i == s.size();
}

bool isPlainWord(std::string_view s) {
    if (s.empty() || !isLetter(s.front()) || s.back() == ' ') return false;
    for (const char c : s)
        if (!(isLetter(c) || isDigit(c) || c == '.' || c == '-' || c == '/' || c == ' '))
            return false;
    return true;
}

// The length of the double-quoted string at the start of `s` (quotes included), or npos when it
// is not closed or holds an escape other than \" \\ \n \t \r \/.
std::size_t quotedLength(std::string_view s) {
    for (std::size_t i = 1; i < s.size(); ++i) {
        if (s[i] == '"') return i + 1;
        if (s[i] == '\\') {
            if (i + 1 >= s.size()) return std::string_view::npos;
            const char e = s[++i];
            if (e != '"' && e != '\\' && e != 'n' && e != 't' && e != 'r' && e != '/')
                return std::string_view::npos;
        }
    }
    return std::string_view::npos;
}

void requireScalar(std::string_view s) {
    if (!s.empty() && s.front() == '"') {
        if (quotedLength(s) != s.size())
            throw OutsideSubset{quoted(s) + " is not one closed double-quoted string"};
        return;
    }
    if (!isNumber(s) && !isPlainWord(s))
        throw OutsideSubset{quoted(s) + " is not a number, a plain word or a double-quoted string"};
}

bool isKeyChar(char c) { return isLetter(c) || isDigit(c) || c == '-'; }

// Checks the lines of one text, one at a time, against the subset.
class SubsetChecker {
  public:
    explicit SubsetChecker(int max_depth) : max_depth_(max_depth) {}

    void line(const LineText& line) {
        if (line.body.empty()) return;
        if (!seen_content_ && line.body == "---") {
            seen_content_ = true;
            return;
        }
        seen_content_ = true;
        if (in_flow_) return flowContinuation(line);
        enterLevel(line.indent);
        if (line.body == "-" || line.body.substr(0, 2) == "- ")
            sequenceItem(trimmed(line.body.substr(1)));
        else
            mapEntry(line.body);
    }

    void finish() const {
        if (in_flow_) throw OutsideSubset{"the text ends inside a flow sequence '[' not closed"};
        if (opener_pending_)
            throw OutsideSubset{"the text ends before key '" + opener_key_ + "''s value"};
    }

  private:
    enum class Kind { Unknown, Map, Sequence };
    struct Level {
        int indent;
        Kind kind;
    };

    void enterLevel(int indent) {
        if (opener_pending_) {
            if (indent <= levels_.back().indent)
                throw OutsideSubset{"key '" + opener_key_ +
                                    "' has no value (its entries or items go deeper)"};
            opener_pending_ = false;
            levels_.push_back({indent, Kind::Unknown});
            requireDepth();
            return;
        }
        if (indent > levels_.back().indent)
            throw OutsideSubset{
                "indented deeper than its level, under a value that has no children"};
        while (indent < levels_.back().indent) levels_.pop_back();
        if (indent != levels_.back().indent)
            throw OutsideSubset{"its indentation matches no enclosing level"};
    }

    void requireKind(Kind kind) {
        Kind& level = levels_.back().kind;
        if (level == Kind::Unknown) level = kind;
        if (level != kind)
            throw OutsideSubset{"mixes '- ' items and 'key: value' entries in one block"};
    }

    void mapEntry(std::string_view body) {
        requireKind(Kind::Map);
        std::size_t k = 0;
        if (body.empty() || !isLetter(body.front()))
            throw OutsideSubset{quoted(body) +
                                " is not 'key: value' (a key starts with a letter or '_')"};
        while (k < body.size() && isKeyChar(body[k])) ++k;
        if (k >= body.size() || body[k] != ':' || (k + 1 < body.size() && body[k + 1] != ' '))
            throw OutsideSubset{quoted(body) + " is not 'key: value'"};
        const std::string_view key = body.substr(0, k);
        const std::string_view value = trimmed(body.substr(k + 1));
        if (value.empty() || value == "!!opencv-matrix") {
            opener_pending_ = true;
            opener_key_ = std::string(key);
        } else {
            checkValue(value);
        }
    }

    void sequenceItem(std::string_view value) {
        requireKind(Kind::Sequence);
        if (value.empty()) throw OutsideSubset{"a '- ' item has no value"};
        checkValue(value);
    }

    // The value after "key: " or "- ": a scalar or the start of a flow sequence.
    void checkValue(std::string_view value) {
        if (value.front() == '{')
            throw OutsideSubset{"holds a flow map '{', which VisGuide does not read"};
        if (value.front() != '[') return requireScalar(value);
        in_flow_ = true;
        flow_owner_indent_ = levels_.back().indent;
        flow_needs_separator_ = false;
        requireDepth();
        flowItems(value.substr(1));
    }

    void flowContinuation(const LineText& line) {
        if (line.indent <= flow_owner_indent_)
            throw OutsideSubset{"a flow sequence's next line must be indented deeper than its key"};
        flowItems(line.body);
    }

    // The items of a flow sequence on one line: scalars separated by ',' and a final ']'.
    void flowItems(std::string_view s) {
        for (s = trimmed(s); !s.empty(); s = trimmed(s)) {
            if (s.front() == ']') {
                if (!trimmed(s.substr(1)).empty())
                    throw OutsideSubset{"text follows the ']' that closes a flow sequence"};
                in_flow_ = false;
                return;
            }
            if (s.front() == ',') {
                if (!flow_needs_separator_)
                    throw OutsideSubset{"a flow sequence holds an empty item"};
                flow_needs_separator_ = false;
                s.remove_prefix(1);
                continue;
            }
            if (flow_needs_separator_)
                throw OutsideSubset{"a flow sequence's items must be separated by ','"};
            if (s.front() == '[' || s.front() == '{')
                throw OutsideSubset{"a flow sequence holds a nested '[' or '{'"};
            std::size_t length = s.front() == '"' ? quotedLength(s) : s.find_first_of(",]");
            if (length == std::string_view::npos) length = s.size();
            requireScalar(trimmed(s.substr(0, length)));
            s.remove_prefix(length);
            flow_needs_separator_ = true;
        }
    }

    void requireDepth() const {
        const int depth = static_cast<int>(levels_.size()) + (in_flow_ ? 1 : 0);
        if (depth > max_depth_)
            throw OutsideSubset{"nests " + std::to_string(depth) +
                                " levels deep, more than the limit of " +
                                std::to_string(max_depth_)};
    }

    int max_depth_;
    std::vector<Level> levels_{{0, Kind::Unknown}};  // the top level, at column 0
    bool seen_content_ = false;
    bool opener_pending_ = false;
    std::string opener_key_;
    bool in_flow_ = false;
    int flow_owner_indent_ = 0;
    bool flow_needs_separator_ = false;
};

bool isYamlHeader(std::string_view body) {
    return body.size() == 9 && body.substr(0, 5) == "%YAML" && (body[5] == ':' || body[5] == ' ') &&
           body.substr(6, 2) == "1." && isDigit(body[8]);
}

}  // namespace

void requireOpenCvYamlSubset(const std::string& text, const std::string& what, int max_depth) {
    SubsetChecker checker(max_depth);
    int number = 0;  // of the line being read, from 1
    try {
        for (std::size_t begin = 0; begin < text.size();) {
            ++number;
            std::size_t end = text.find('\n', begin);
            if (end == std::string::npos) end = text.size();
            const std::string_view raw(text.data() + begin, end - begin);
            const bool header_line = number == 1 && !raw.empty() && raw.front() == '%';
            const LineText line = splitLine(raw, header_line);
            if (header_line) {
                if (!isYamlHeader(line.body)) throw OutsideSubset{"the header is not '%YAML:1.0'"};
            } else {
                checker.line(line);
            }
            begin = end + 1;
        }
        checker.finish();
    } catch (const OutsideSubset& e) {
        throw InputLimitError(what + ": line " + std::to_string(number) + ": " + e.why);
    }
}

}  // namespace visguide
