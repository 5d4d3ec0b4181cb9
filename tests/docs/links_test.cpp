// README.md and docs/**/*.md: every relative link names a file or folder of the repository, and
// every #anchor a heading of its page (GitHub's anchor rule), so a moved page cannot leave a
// dead link behind. The code's citations of docs/ ("docs/methods/pyshoe.md s4.2") name a page
// and a numbered section that exist, and no source file cites a document or an issue the
// repository does not hold.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

namespace fs = std::filesystem;

namespace {

const fs::path kRoot{PDR_SOURCE_DIR};

std::vector<std::string> read_lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// GitHub's heading anchor: lower case, punctuation other than '-' and '_' dropped, spaces to '-'.
std::string anchor_of(const std::string& heading) {
  std::string a;
  for (const char ch : heading) {
    const auto c = static_cast<unsigned char>(ch);
    if (std::isalnum(c) || c == '-' || c == '_' || c >= 0x80)
      a += static_cast<char>(std::tolower(c));
    else if (c == ' ')
      a += '-';
  }
  return a;
}

bool fence(const std::string& line) { return line.rfind("```", 0) == 0; }

std::set<std::string> anchors_of(const fs::path& page) {
  std::set<std::string> out;
  bool in_code = false;
  for (const auto& line : read_lines(page)) {
    if (fence(line)) in_code = !in_code;
    if (in_code || line.empty() || line[0] != '#') continue;
    const auto text = line.find_first_not_of('#');
    if (text == std::string::npos) continue;
    std::string heading = line.substr(text);
    heading.erase(0, heading.find_first_not_of(' '));
    heading.erase(std::remove(heading.begin(), heading.end(), '`'), heading.end());
    out.insert(anchor_of(heading));
  }
  return out;
}

struct Link {
  std::string where;  // file:line
  fs::path page;
  std::string target;
};

std::vector<Link> links_of(const fs::path& page) {
  static const std::regex code_span("`[^`]*`");
  static const std::regex link(R"(\]\(([^)\s]+)\))");
  std::vector<Link> out;
  const auto lines = read_lines(page);
  bool in_code = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (fence(lines[i])) in_code = !in_code;
    if (in_code) continue;
    const std::string text = std::regex_replace(lines[i], code_span, "");
    for (std::sregex_iterator m(text.begin(), text.end(), link), end; m != end; ++m)
      out.push_back({fs::relative(page, kRoot).string() + ":" + std::to_string(i + 1), page, (*m)[1]});
  }
  return out;
}

std::vector<fs::path> pages() {
  std::vector<fs::path> out{kRoot / "README.md"};
  for (const auto& e : fs::recursive_directory_iterator(kRoot / "docs"))
    if (e.is_regular_file() && e.path().extension() == ".md") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// "" when the link resolves, else what is wrong with it.
std::string problem(const Link& l) {
  const std::string& t = l.target;
  if (t.rfind("http://", 0) == 0 || t.rfind("https://", 0) == 0 || t.rfind("mailto:", 0) == 0) return "";
  const auto hash = t.find('#');
  const std::string file = t.substr(0, hash);
  const fs::path target = file.empty() ? l.page : (l.page.parent_path() / file).lexically_normal();
  if (!fs::exists(target)) return "no file " + fs::relative(target, kRoot).string();
  if (hash != std::string::npos && target.extension() == ".md") {
    const std::string anchor = t.substr(hash + 1);
    if (anchors_of(target).count(anchor) == 0)
      return "no heading #" + anchor + " in " + fs::relative(target, kRoot).string();
  }
  return "";
}

// Every numbered heading of a page: "## 4. The filter" and "### 4.2 Initialisation" give 4, 4.2.
std::set<std::string> sections_of(const fs::path& page) {
  static const std::regex numbered(R"(^#{2,4} (\d+(?:\.\d+)?)\.? )");
  std::set<std::string> out;
  for (const auto& line : read_lines(page)) {
    std::smatch m;
    if (std::regex_search(line, m, numbered)) out.insert(m[1]);
  }
  return out;
}

std::vector<fs::path> source_files() {
  std::vector<fs::path> out;
  for (const char* folder : {"engine", "stats", "datasets", "reports", "experiments", "tests", "configs", ".ci"}) {
    for (const auto& e : fs::recursive_directory_iterator(kRoot / folder)) {
      const auto ext = e.path().extension();
      if (e.is_regular_file() && (ext == ".cpp" || ext == ".hpp" || ext == ".py" || ext == ".sh" || ext == ".yaml" ||
                                  ext == ".txt" || ext.empty()))
        out.push_back(e.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

// "" when a citation "docs/<page> sN[-sM]" names an existing page and sections, else the problem.
std::string citation_problem(const std::string& page, const std::string& first, const std::string& last) {
  const fs::path p = kRoot / page;
  if (!fs::exists(p)) return "no page " + page;
  const auto sections = sections_of(p);
  for (const auto& s : {first, last})
    if (!s.empty() && sections.count(s) == 0) return "no section " + s + " in " + page;
  return "";
}

}  // namespace

TEST_CASE("the code's citations of docs/ name pages and sections that exist", "[docs]") {
  static const std::regex citation(R"(docs/([A-Za-z0-9_/-]+\.md)(?:[ (]+s(\d+(?:\.\d+)?)(?:-s(\d+))?)?)");
  std::size_t cited = 0;
  for (const auto& file : source_files()) {
    if (file.parent_path() == kRoot / "tests" / "docs") continue;  // this file's own examples
    const auto lines = read_lines(file);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      for (std::sregex_iterator m(lines[i].begin(), lines[i].end(), citation), end; m != end; ++m) {
        ++cited;
        INFO(fs::relative(file, kRoot).string() << ":" << i + 1 << ": " << (*m)[0]);
        CHECK(citation_problem("docs/" + (*m)[1].str(), (*m)[2], (*m)[3]) == "");
      }
    }
  }
  CHECK(cited > 50);  // the methods pages are cited throughout engine/ and tests/
}

TEST_CASE("no source file cites the spec folder or an issue number", "[docs]") {
  // Built so that this file does not match itself.
  static const std::regex forbidden(std::string("shared/spe") + "c|[Ii]ssues? [0-9]");
  for (const auto& file : source_files()) {
    const auto lines = read_lines(file);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      INFO(fs::relative(file, kRoot).string() << ":" << i + 1 << ": " << lines[i]);
      CHECK_FALSE(std::regex_search(lines[i], forbidden));
    }
  }
}

TEST_CASE("every relative link in README.md and docs/ resolves", "[docs]") {
  std::size_t checked = 0;
  for (const auto& page : pages()) {
    for (const auto& l : links_of(page)) {
      ++checked;
      INFO(l.where << ": (" << l.target << ")");
      CHECK(problem(l) == "");
    }
  }
  CHECK(checked > 50);  // the README alone links every docs page
}

TEST_CASE("the checks find a dead file, anchor, page and section", "[docs]") {
  const fs::path readme = kRoot / "README.md";
  // Pages no checkout holds, named at run time so that no source line cites a missing page.
  const std::string absent_page = "docs/absent-page" + std::string(".md");
  const std::string absent_method = "docs/methods/absent-page" + std::string(".md");
  REQUIRE_FALSE(fs::exists(kRoot / absent_page));
  REQUIRE_FALSE(fs::exists(kRoot / absent_method));
  CHECK(problem({"x", readme, absent_page}) == "no file " + absent_page);
  CHECK(problem({"x", readme, "#no-such-heading"}) == "no heading #no-such-heading in README.md");
  CHECK(problem({"x", readme, "#quick-start"}).empty());
  CHECK(problem({"x", kRoot / "docs" / "index.md", "../README.md#your-own-walks"}).empty());
  CHECK(anchor_of("Big sweeps: shards, Slurm, GNU parallel") == "big-sweeps-shards-slurm-gnu-parallel");
  CHECK(citation_problem("docs/methods/pyshoe.md", "4.2", "").empty());
  CHECK(citation_problem("docs/methods/pyshoe.md", "4.9", "") == "no section 4.9 in docs/methods/pyshoe.md");
  CHECK(citation_problem(absent_method, "", "") == "no page " + absent_method);
}
