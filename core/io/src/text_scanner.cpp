#include "text_scanner.hpp"

#include <charconv>
#include <climits>
#include <cmath>

#include "ralign/errors.hpp"

namespace ralign::io::detail {

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

std::string quoted(std::string_view token) {
  constexpr std::size_t kMax = 40;  // a binary blob must not flood the message
  std::string s(token.substr(0, kMax));
  if (token.size() > kMax) s += "...";
  return "'" + s + "'";
}

// from_chars refuses a leading '+', which some writers emit.
std::string_view without_plus(std::string_view token) {
  if (token.size() > 1 && token.front() == '+' && token[1] != '-') token.remove_prefix(1);
  return token;
}

}  // namespace

bool parse_integer(std::string_view token, long long& value) {
  token = without_plus(token);
  const char* end = token.data() + token.size();
  auto [ptr, ec] = std::from_chars(token.data(), end, value);
  return ec == std::errc() && ptr == end && !token.empty();
}

bool parse_real(std::string_view token, double& value) {
  // from_chars, unlike strtod, ignores the global locale's decimal point.
  token = without_plus(token);
  const char* end = token.data() + token.size();
  auto [ptr, ec] = std::from_chars(token.data(), end, value);
  return ec == std::errc() && ptr == end && !token.empty();
}

std::vector<std::string_view> split_tokens(std::string_view line) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    std::size_t start = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
  return tokens;
}

std::string count_of(long long n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

std::string count_of(long long n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

TextScanner::TextScanner(std::string_view text, std::string source, int first_line, char comment)
    : text_(text),
      source_(std::move(source)),
      line_(first_line),
      token_line_(first_line),
      comment_(comment) {}

void TextScanner::skip_space() {
  while (pos_ < text_.size()) {
    char c = text_[pos_];
    if (c == '\n') {
      ++line_;
    } else if (comment_ != '\0' && c == comment_) {
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      continue;
    } else if (!is_space(c)) {
      return;
    }
    ++pos_;
  }
}

bool TextScanner::at_end() {
  skip_space();
  return pos_ >= text_.size();
}

std::string_view TextScanner::token(const char* what) {
  if (at_end()) {
    // Name the file's last line, not the empty one after its final newline.
    token_line_ = !text_.empty() && text_.back() == '\n' ? line_ - 1 : line_;
    fail(std::string("unexpected end of file, expected ") + what);
  }
  std::size_t start = pos_;
  while (pos_ < text_.size() && !is_space(text_[pos_]) &&
         !(comment_ != '\0' && text_[pos_] == comment_)) {
    ++pos_;
  }
  token_line_ = line_;
  return text_.substr(start, pos_ - start);
}

std::string_view TextScanner::peek() {
  auto saved_pos = pos_;
  auto saved_line = line_;
  auto saved_token_line = token_line_;
  std::string_view t = at_end() ? std::string_view() : token("");
  pos_ = saved_pos;
  line_ = saved_line;
  token_line_ = saved_token_line;
  return t;
}

long long TextScanner::integer(const char* what) { return integer(token(what), what); }

int TextScanner::index(const char* what) {
  long long value = integer(what);
  if (value < INT_MIN || value > INT_MAX) {
    fail(std::string(what) + " " + std::to_string(value) + " is out of range");
  }
  return static_cast<int>(value);
}

long long TextScanner::count(const char* what) {
  long long value = integer(what);
  if (value < 0 || static_cast<unsigned long long>(value) > text_.size()) {
    fail(std::string(what) + " " + std::to_string(value) + " is not a valid count");
  }
  return value;
}

long long TextScanner::integer(std::string_view token, const char* what) const {
  long long value = 0;
  if (!parse_integer(token, value))
    fail(std::string("expected ") + what + ", got " + quoted(token));
  return value;
}

double TextScanner::real(std::string_view token, const char* what) const {
  double value = 0;
  if (!parse_real(token, value)) fail(std::string("expected ") + what + ", got " + quoted(token));
  return value;
}

double TextScanner::finite(std::string_view token, const char* what) const {
  double value = real(token, what);
  if (!std::isfinite(value)) fail(std::string(what) + " is not a finite number: " + quoted(token));
  return value;
}

double TextScanner::real(const char* what) { return real(token(what), what); }

double TextScanner::finite(const char* what) { return finite(token(what), what); }

void TextScanner::expect(std::string_view keyword) {
  std::string k(keyword);
  std::string_view t = token(k.c_str());
  if (t != keyword) fail("expected " + k + ", got " + quoted(t));
}

std::string_view TextScanner::rest_of_line() {
  token_line_ = line_;
  std::size_t start = pos_;
  while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  std::string_view line = text_.substr(start, pos_ - start);
  if (pos_ < text_.size()) {
    ++pos_;
    ++line_;
  }
  if (comment_ != '\0') line = line.substr(0, line.find(comment_));
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return line;
}

void TextScanner::fail(const std::string& what) const { fail_at(token_line_, what); }

void TextScanner::fail_at(int line, const std::string& what) const {
  throw MeshError(source_ + ":" + std::to_string(line) + ": " + what);
}

}  // namespace ralign::io::detail
