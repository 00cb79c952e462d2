#pragma once
// Private to freecut_io: the tokenizer and number parser shared by the text
// readers (OBJ, OFF, ASCII PLY, ASCII STL). Everything works on views into a
// buffer read once; numbers go through std::from_chars, which is locale
// independent and does not allocate.

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <system_error>

namespace freecut::io::detail {

[[nodiscard]] constexpr bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

/// Iterates over the lines of a text (LF or CRLF), counting them from 1.
class LineReader {
public:
    explicit LineReader(std::string_view text) : text_(text) {}

    /// Next line without its line break; false at the end of the text.
    bool next(std::string_view& line) {
        if (position_ >= text_.size()) {
            return false;
        }
        const char* begin = text_.data() + position_;
        const void* newline = std::memchr(begin, '\n', text_.size() - position_);
        const std::size_t length = newline != nullptr
                                       ? static_cast<std::size_t>(static_cast<const char*>(newline) - begin)
                                       : text_.size() - position_;
        line = std::string_view(begin, length);
        if (!line.empty() && line.back() == '\r') {
            line.remove_suffix(1);
        }
        position_ += length + 1;
        ++lineNumber_;
        return true;
    }

    /// 1-based number of the line last returned by next() (0 before the first).
    [[nodiscard]] std::size_t lineNumber() const { return lineNumber_; }
    /// Byte offset just after the line last returned (where the next one starts).
    [[nodiscard]] std::size_t offset() const { return position_ < text_.size() ? position_ : text_.size(); }

private:
    std::string_view text_;
    std::size_t position_ = 0;
    std::size_t lineNumber_ = 0;
};

/// Whitespace-separated tokens of one line.
class Tokens {
public:
    explicit Tokens(std::string_view line) : rest_(line) {}

    /// Next token; false when the line has no more.
    bool next(std::string_view& token) {
        skipSpace();
        if (rest_.empty()) {
            return false;
        }
        std::size_t length = 0;
        while (length < rest_.size() && !isSpace(rest_[length])) {
            ++length;
        }
        token = rest_.substr(0, length);
        rest_.remove_prefix(length);
        return true;
    }

    /// True when only whitespace is left.
    [[nodiscard]] bool atEnd() {
        skipSpace();
        return rest_.empty();
    }

    /// Number of tokens left (does not consume them).
    [[nodiscard]] std::size_t countRemaining() const {
        Tokens copy = *this;
        std::size_t count = 0;
        std::string_view ignored;
        while (copy.next(ignored)) {
            ++count;
        }
        return count;
    }

private:
    void skipSpace() {
        while (!rest_.empty() && isSpace(rest_.front())) {
            rest_.remove_prefix(1);
        }
    }

    std::string_view rest_;
};

/// Whitespace-separated tokens across lines (for formats whose records are
/// not tied to lines, such as an ASCII PLY body), tracking the line number.
class TokenStream {
public:
    TokenStream(std::string_view text, std::size_t firstLine) : text_(text), line_(firstLine) {}

    /// Next token; false at the end of the text.
    bool next(std::string_view& token) {
        std::size_t line = line_;
        while (position_ < text_.size() && (isSpace(text_[position_]) || text_[position_] == '\n')) {
            if (text_[position_] == '\n') {
                ++line;
            }
            ++position_;
        }
        if (position_ >= text_.size()) {
            return false;  // line() stays on the last token: that is where the data ran out
        }
        line_ = line;
        const std::size_t start = position_;
        while (position_ < text_.size() && !isSpace(text_[position_]) && text_[position_] != '\n') {
            ++position_;
        }
        token = text_.substr(start, position_ - start);
        return true;
    }

    /// Line of the token last returned.
    [[nodiscard]] std::size_t line() const { return line_; }

private:
    std::string_view text_;
    std::size_t position_ = 0;
    std::size_t line_;
};

/// Parses a whole token as a decimal floating-point number (a leading '+' is
/// accepted; "nan" and "inf" parse, callers check finiteness). False when the
/// token is not entirely a number.
[[nodiscard]] inline bool parseDouble(std::string_view token, double& value) {
    if (!token.empty() && token.front() == '+') {
        token.remove_prefix(1);
    }
    const char* end = token.data() + token.size();
    const auto [stop, status] = std::from_chars(token.data(), end, value);
    // Out-of-range values are still numbers; keep them so the finiteness
    // check reports "non-finite" rather than "malformed".
    if (status == std::errc::result_out_of_range) {
        value = HUGE_VAL;
        return stop == end;
    }
    return status == std::errc() && stop == end && !token.empty();
}

/// Parses a whole token as a decimal integer (a leading '+' is accepted).
[[nodiscard]] inline bool parseInteger(std::string_view token, std::int64_t& value) {
    if (!token.empty() && token.front() == '+') {
        token.remove_prefix(1);
    }
    const char* end = token.data() + token.size();
    const auto [stop, status] = std::from_chars(token.data(), end, value);
    return status == std::errc() && stop == end && !token.empty();
}

/// True when the token is written as an integer (no '.', exponent or letters).
[[nodiscard]] inline bool looksLikeInteger(std::string_view token) {
    std::int64_t ignored = 0;
    return parseInteger(token, ignored);
}

/// Cuts a '#' comment off a line.
[[nodiscard]] inline std::string_view stripComment(std::string_view line) {
    const std::size_t hash = line.find('#');
    return hash == std::string_view::npos ? line : line.substr(0, hash);
}

/// Quotes a token for an error message, shortened so binary junk stays readable.
[[nodiscard]] inline std::string quoted(std::string_view token) {
    constexpr std::size_t kMaxQuotedLength = 40;
    std::string text = "'";
    text.append(token.substr(0, kMaxQuotedLength));
    if (token.size() > kMaxQuotedLength) {
        text += "...";
    }
    text += "'";
    return text;
}

}  // namespace freecut::io::detail
