// Whitespace-separated tokens of a text file with the line they are on, so
// that every parse error can say "source:line: what".
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace ralign::io::detail {

// Locale-independent number parsing of a whole token (no trailing junk).
// parse_real accepts "nan" and "inf" (callers decide whether to refuse them)
// and a leading '+'.
bool parse_integer(std::string_view token, long long& value);
bool parse_real(std::string_view token, double& value);
// Splits a line at whitespace.
std::vector<std::string_view> split_tokens(std::string_view line);
// "1 triangle", "3 triangles"; "1 tetrahedron", "3 tetrahedra" with the plural given.
std::string count_of(long long n, const std::string& noun);
std::string count_of(long long n, const std::string& one, const std::string& many);

class TextScanner {
 public:
  // `first_line` numbers a text that starts inside a larger file.
  // `comment`: when non-zero, from it to the end of the line is skipped.
  TextScanner(std::string_view text, std::string source, int first_line = 1, char comment = '\0');

  bool eof() const { return pos_ >= text_.size(); }  // nothing left, not even whitespace
  bool at_end();                             // true when only whitespace (and comments) remain
  std::string_view token(const char* what);  // throws "unexpected end of file, expected WHAT"
  std::string_view peek();                   // the next token without consuming it ("" at end)
  long long integer(const char* what);       // throws "expected WHAT, got 'tok'"
  int index(const char* what);               // an integer that fits in int
  // A non-negative count no larger than the text (each item takes at least a
  // character), so a corrupt header cannot make the reader allocate wildly.
  long long count(const char* what);
  double real(const char* what);
  double finite(const char* what);        // a real that is neither nan nor inf
  void expect(std::string_view keyword);  // throws "expected KEYWORD, got 'tok'"
  // The rest of the current line (after the last token), consumed with its
  // newline; errors raised next still name this line.
  std::string_view rest_of_line();
  // Parse a token already split from a line, failing with this scanner's line.
  long long integer(std::string_view token, const char* what) const;
  double real(std::string_view token, const char* what) const;
  double finite(std::string_view token, const char* what) const;

  int line() const { return token_line_; }  // line of the last token read
  const std::string& source() const { return source_; }
  [[noreturn]] void fail(const std::string& what) const;  // MeshError "source:line: what"
  [[noreturn]] void fail_at(int line, const std::string& what) const;

 private:
  void skip_space();

  std::string_view text_;
  std::string source_;
  std::size_t pos_ = 0;
  int line_;        // line at pos_
  int token_line_;  // line of the last token
  char comment_;
};

}  // namespace ralign::io::detail
