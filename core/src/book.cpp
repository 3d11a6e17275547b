// `texplore reproduce`: finding the book's experiment files.
#include "texplore/core/book.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>

#include "texplore/sdk/error.hpp"

namespace fs = std::filesystem;

namespace texplore {

namespace {
std::vector<std::string> book_dirs() {
  std::vector<std::string> dirs;
  if (const char* e = std::getenv("TEXPLORE_BOOK_DIR")) dirs.push_back(e);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back((exe.parent_path().parent_path() / "share/texplore/experiments/book").string());
  dirs.push_back("experiments/book");
#ifdef TEXPLORE_SOURCE_BOOK_DIR
  dirs.push_back(TEXPLORE_SOURCE_BOOK_DIR);
#endif
  return dirs;
}

// "6.18", "Fig6-18.yaml" and "fig6_18" all become "fig6_18".
std::string normalize(std::string s) {
  s = fs::path(s).filename().string();
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (s.size() > 5 && s.compare(s.size() - 5, 5, ".yaml") == 0) s.resize(s.size() - 5);
  for (auto& c : s)
    if (c == '.' || c == '-') c = '_';
  if (!s.empty() && std::isdigit(static_cast<unsigned char>(s[0]))) s = "fig" + s;
  return s;
}
}  // namespace

std::vector<BookFigure> book_figures() {
  std::vector<BookFigure> out;
  std::error_code ec;
  for (const auto& d : book_dirs()) {
    if (!fs::is_directory(d, ec)) continue;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(d, ec))
      if (e.path().extension() == ".yaml") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      BookFigure b;
      b.id = f.stem().string();
      b.file = f.string();
      try {
        YAML::Node n = YAML::LoadFile(b.file);
        b.title = n["description"].as<std::string>("");
      } catch (const std::exception&) {
      }
      out.push_back(b);
    }
    if (!out.empty()) break;  // the first folder that has figures
  }
  return out;
}

std::vector<BookFigure> book_figures(const std::vector<PackageInfo>& packages) {
  std::vector<BookFigure> out = book_figures();
  std::error_code ec;
  for (const auto& pkg : packages) {
    if (pkg.experiments.empty()) continue;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(pkg.experiments, ec))
      if (e.path().extension() == ".yaml") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      BookFigure b;
      b.id = pkg.name + "/" + f.stem().string();
      b.file = f.string();
      b.package = pkg.name;
      try {
        YAML::Node n = YAML::LoadFile(b.file);
        b.title = n["description"].as<std::string>("");
      } catch (const std::exception&) {
      }
      out.push_back(b);
    }
  }
  return out;
}

BookFigure find_book_figure(const std::string& name) { return find_book_figure(name, {}); }

BookFigure find_book_figure(const std::string& name, const std::vector<PackageInfo>& packages) {
  std::error_code ec;
  if (fs::is_regular_file(name, ec)) return {fs::path(name).stem().string(), name, "", ""};
  const auto all = book_figures(packages);
  if (const auto slash = name.find('/'); slash != std::string::npos) {  // PACKAGE/EXPERIMENT
    auto plain = [](std::string t) {
      for (auto& c : t) c = c == '-' || c == '.' ? '_' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (t.size() > 5 && t.compare(t.size() - 5, 5, ".yaml") == 0) t.resize(t.size() - 5);
      return t;
    };
    const std::string pkg = name.substr(0, slash), want = plain(name.substr(slash + 1));
    std::vector<BookFigure> hits;
    std::string known;
    for (const auto& b : all) {
      if (b.package != pkg) continue;
      known += (known.empty() ? "" : ", ") + b.id;
      const std::string id = plain(b.id.substr(b.id.find('/') + 1));
      if (id == want) return b;
      if (id.rfind(want, 0) == 0 && id.size() > want.size() && id[want.size()] == '_') hits.push_back(b);
    }
    if (hits.size() == 1) return hits[0];
    if (hits.size() > 1)
      throw tx::Error(TX_ERR_INVALID_ARGUMENT, "experiment '" + name + "' is ambiguous (matches several of: " + known + ")");
    bool have = false;
    for (const auto& p : packages) have = have || p.name == pkg;
    if (!have) throw tx::Error(TX_ERR_NOT_FOUND, "no package '" + pkg + "' found (see 'texplore plugins')");
    throw tx::Error(TX_ERR_NOT_FOUND, "unknown experiment '" + name + "' (package " + pkg + " has: " +
                                          (known.empty() ? "none" : known) + ")");
  }
  const std::string want = normalize(name);
  std::vector<BookFigure> hits;
  for (const auto& b : all) {
    if (!b.package.empty()) continue;
    const std::string id = normalize(b.id);
    if (id == want) return b;
    // "fig6_18" matches "fig6_18_two_rooms", not "fig6_180".
    if (id.rfind(want, 0) == 0 && id.size() > want.size() && id[want.size()] == '_') hits.push_back(b);
  }
  if (hits.size() == 1) return hits[0];
  std::string known;
  for (const auto& b : all) known += (known.empty() ? "" : ", ") + b.id;
  if (hits.size() > 1)
    throw tx::Error(TX_ERR_INVALID_ARGUMENT, "figure '" + name + "' is ambiguous (matches several of: " + known + ")");
  if (all.empty())
    throw tx::Error(TX_ERR_NOT_FOUND, "no book experiments found (looked for experiments/book in the install's "
                                      "share folder, the current folder and the source tree)");
  throw tx::Error(TX_ERR_NOT_FOUND, "unknown figure '" + name + "' (known: " + known + ")");
}

}  // namespace texplore
