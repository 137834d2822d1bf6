#pragma once
// What the tests read of a Markdown file (README.md): the lines of its code blocks and the
// spans in backticks of the rest, so that a check rests on commands and names, not on sentences.
#include <algorithm>
#include <string>
#include <vector>

namespace codrive::test {

struct Markdown {
  std::vector<std::string> code;  ///< every line of every code block, without its indentation
  std::string prose;              ///< everything else, a blank line where a code block was
};

/// Splits `text` into code blocks (fenced by ``` or ~~~, or indented four spaces after a blank
/// line) and prose.
inline Markdown splitMarkdown(const std::string& text) {
  Markdown md;
  std::string fence;  // the open fence, "" outside a fenced block
  bool blank_before = true, indented_block = false;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    const std::string line = text.substr(at, end - at);
    at = end + 1;
    const std::size_t first = line.find_first_not_of(' ');
    const std::string trimmed = first == std::string::npos ? "" : line.substr(first);
    const bool is_fence = first != std::string::npos && first < 4 &&
                          (trimmed.rfind("```", 0) == 0 || trimmed.rfind("~~~", 0) == 0);
    if (!fence.empty()) {
      if (is_fence && trimmed.rfind(fence, 0) == 0) fence.clear();
      else md.code.push_back(line);
    } else if (is_fence) {
      fence = trimmed.substr(0, 3);
      md.prose += "\n";
    } else if (first != std::string::npos && first >= 4 && (blank_before || indented_block)) {
      indented_block = true;
      md.code.push_back(line.substr(4));
      md.prose += "\n";
    } else {
      indented_block = indented_block && trimmed.empty();
      md.prose += line + "\n";
    }
    blank_before = trimmed.empty();
  }
  return md;
}

/// The spans between single backticks in `prose` (a span may run over a line break).
inline std::vector<std::string> codeSpans(const std::string& prose) {
  std::vector<std::string> spans;
  for (std::size_t open = prose.find('`'); open != std::string::npos; open = prose.find('`', open)) {
    const std::size_t close = prose.find('`', open + 1);
    if (close == std::string::npos) break;
    spans.push_back(prose.substr(open + 1, close - open - 1));
    open = close + 1;
  }
  return spans;
}

}  // namespace codrive::test
