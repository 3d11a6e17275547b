// `texplore reproduce`: the experiment files of the book's figures
// (experiments/book), found wherever texplore is installed or built.
#pragma once

#include <string>
#include <vector>

namespace texplore {

struct BookFigure {
  std::string id;     // "fig6_18"
  std::string file;   // its YAML
  std::string title;  // the file's description
};

// The folders searched for experiments/book ($TEXPLORE_BOOK_DIR, the
// installed share dir, the current folder, the source tree), in that order;
// the figures of the first that has any.
std::vector<BookFigure> book_figures();

// Finds "6.18", "fig6.18", "fig6_18", "fig6_18_two_rooms" or a path. Throws
// tx::Error for an unknown or ambiguous name, listing the known figures.
BookFigure find_book_figure(const std::string& name);

}  // namespace texplore
