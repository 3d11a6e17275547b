// `texplore reproduce`: the experiment files of the book's figures
// (experiments/book), found wherever texplore is installed or built.
#pragma once

#include <string>
#include <vector>

#include "texplore/core/runtime.hpp"

namespace texplore {

struct BookFigure {
  std::string id;     // "fig6_18"
  std::string file;   // its YAML
  std::string title;  // the file's description
  std::string package;  // "" for the book's, else the package it comes from
};

// The folders searched for experiments/book ($TEXPLORE_BOOK_DIR, the
// installed share dir, the current folder, the source tree), in that order;
// the figures of the first that has any.
std::vector<BookFigure> book_figures();
// Those, then every experiment file of the packages (id PACKAGE/STEM).
std::vector<BookFigure> book_figures(const std::vector<PackageInfo>& packages);

// Finds "6.18", "fig6.18", "fig6_18", "fig6_18_two_rooms" or a path. Throws
// tx::Error for an unknown or ambiguous name, listing the known figures.
BookFigure find_book_figure(const std::string& name);
// Also PACKAGE/EXPERIMENT (or a unique prefix of EXPERIMENT) of `packages`.
BookFigure find_book_figure(const std::string& name, const std::vector<PackageInfo>& packages);

}  // namespace texplore
