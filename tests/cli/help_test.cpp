// README.md and motionlab-cli's --help cannot drift: the README's command table names the
// commands that the tool help lists and, row by row, the options that each command's help
// lists; its analyze field table names the fields that analyze --help lists and analyze prints.
// Only names are compared; a failure says which names are on one side only.
// [SECTION] Running the tool
// [SECTION] Reading README.md
// [SECTION] Reading --help
// [SECTION] Tests
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "support/shell.h"

namespace fs = std::filesystem;

namespace {

using Names = std::set<std::string>;

const fs::path kSourceDir = MOTIONLAB_SOURCE_DIR;
const std::string kCli = MOTIONLAB_CLI_PATH;

// [SECTION] Running the tool

struct Output {
    int exitCode = -1;
    std::string out;  // stdout only; stderr goes to the test's
};

Output runCli(const std::vector<std::string>& args) {
    std::string command = motionlab::test::shellQuote(kCli);
    for (const std::string& a : args)
        command.append(" ").append(motionlab::test::shellQuote(a));
    const motionlab::test::ShellResult shell = motionlab::test::runShell(command);
    Output result;
    result.exitCode = shell.exitCode;
    result.out = shell.out;
    return result;
}

// The help text of `motionlab-cli ARGS`, which must exit with 0.
std::string helpOf(const std::vector<std::string>& args) {
    const Output r = runCli(args);
    EXPECT_EQ(r.exitCode, 0) << "motionlab-cli exited with " << r.exitCode;
    return r.out;
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> result;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        result.push_back(line);
    return result;
}

// Success when both sides hold the same names; otherwise a failure listing the names that only
// one side has.
::testing::AssertionResult sameNames(const Names& a, std::string_view aName, const Names& b,
                                     std::string_view bName) {
    if (a == b) return ::testing::AssertionSuccess();
    auto onlyIn = [](const Names& x, const Names& y) {
        std::string list;
        for (const std::string& name : x)
            if (!y.contains(name)) list += (list.empty() ? "" : ", ") + name;
        return list.empty() ? std::string("(none)") : list;
    };
    return ::testing::AssertionFailure() << "\nonly in " << aName << ": " << onlyIn(a, b)
                                         << "\nonly in " << bName << ": " << onlyIn(b, a);
}

// [SECTION] Reading README.md

std::string readFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The cells of a Markdown table row "| a | b \| c |": {"a", "b \| c"} (an escaped bar stays).
std::vector<std::string> cells(const std::string& row) {
    std::vector<std::string> result;
    std::string cell;
    for (std::size_t i = 1; i < row.size(); ++i) {
        if (row[i] == '\\' && i + 1 < row.size() && row[i + 1] == '|') {
            cell += "\\|";
            ++i;
        } else if (row[i] == '|') {
            const std::size_t first = cell.find_first_not_of(' ');
            const std::size_t last = cell.find_last_not_of(' ');
            result.push_back(first == std::string::npos ? ""
                                                        : cell.substr(first, last - first + 1));
            cell.clear();
        } else {
            cell += row[i];
        }
    }
    return result;
}

// The first cells of the rows of the table whose header line is header (without the header and
// its "| --- |" line); empty when markdown has no such table.
std::vector<std::string> firstCells(const std::string& markdown, std::string_view header) {
    const std::vector<std::string> all = lines(markdown);
    std::vector<std::string> result;
    std::size_t i = 0;
    while (i < all.size() && all[i] != header)
        ++i;
    for (i += 2; i < all.size() && all[i].starts_with('|'); ++i) {
        const std::vector<std::string> row = cells(all[i]);
        if (!row.empty()) result.push_back(row[0]);
    }
    return result;
}

bool isNameStart(char c) {
    return c >= 'a' && c <= 'z';
}
bool isNameChar(char c, char extra) {
    return isNameStart(c) || (c >= '0' && c <= '9') || c == extra;
}

// The name that starts at text[at] (a lowercase letter, then letters, digits or extra).
std::string nameAt(std::string_view text, std::size_t at, char extra) {
    if (at >= text.size() || !isNameStart(text[at])) return {};
    std::size_t end = at + 1;
    while (end < text.size() && isNameChar(text[end], extra))
        ++end;
    return std::string(text.substr(at, end - at));
}

// Every "--name" in text.
Names optionNames(std::string_view text) {
    Names result;
    for (std::size_t at = text.find("--"); at != std::string_view::npos;
         at = text.find("--", at + 2)) {
        if (const std::string name = nameAt(text, at + 2, '-'); !name.empty()) result.insert(name);
    }
    return result;
}

// Every `span` in text.
Names backticked(std::string_view text) {
    Names result;
    for (std::size_t open = text.find('`'); open != std::string_view::npos;) {
        const std::size_t close = text.find('`', open + 1);
        if (close == std::string_view::npos) break;
        result.insert(std::string(text.substr(open + 1, close - open - 1)));
        open = text.find('`', close + 1);
    }
    return result;
}

// The README's command table: for each row, the command (the first word of its first cell) and
// the --option names of that cell ("[--scheme ..]" counts as scheme).
std::map<std::string, Names> readmeCommands(const std::string& readme) {
    std::map<std::string, Names> result;
    for (const std::string& cell : firstCells(readme, "| command | what it prints |")) {
        if (cell.find_first_not_of('`') == std::string::npos) continue;
        const std::string synopsis = cell.substr(cell.find_first_not_of('`'));
        result[synopsis.substr(0, synopsis.find_first_of(" `"))] = optionNames(cell);
    }
    return result;
}

// The fields the README's analyze table names: every `name` of its first cells.
Names readmeAnalyzeFields(const std::string& readme) {
    Names result;
    for (const std::string& cell : firstCells(readme, "| field | meaning |"))
        result.merge(backticked(cell));
    return result;
}

// [SECTION] Reading --help

// The lines after the line `title` up to the next empty line.
std::vector<std::string> block(const std::string& help, std::string_view title) {
    const std::vector<std::string> all = lines(help);
    std::vector<std::string> result;
    std::size_t i = 0;
    while (i < all.size() && all[i] != title)
        ++i;
    for (++i; i < all.size() && !all[i].empty(); ++i)
        result.push_back(all[i]);
    return result;
}

// The commands the tool help lists: the first word of each line of its "commands:" block.
Names helpCommands(const std::string& toolHelp) {
    Names result;
    for (const std::string& line : block(toolHelp, "commands:")) {
        std::istringstream words(line);
        std::string name;
        if (words >> name) result.insert(name);
    }
    return result;
}

// The options a command's help lists in its "options:" block (none when it has no such block).
Names helpOptions(const std::string& commandHelp) {
    Names result;
    for (const std::string& line : block(commandHelp, "options:")) {
        if (!line.starts_with("  --")) continue;
        if (const std::string name = nameAt(line, 4, '-'); !name.empty()) result.insert(name);
    }
    return result;
}

// The fields analyze --help lists after its options: the lines "  name   meaning".
Names helpAnalyzeFields(const std::string& analyzeHelp) {
    const std::size_t options = analyzeHelp.find("\noptions:\n");
    const std::size_t details =
        options == std::string::npos ? 0 : analyzeHelp.find("\n\n", options + 1);
    Names result;
    if (details == std::string::npos) return result;
    for (const std::string& line : lines(analyzeHelp.substr(details))) {
        // "  name   meaning": a name right after two spaces, and two spaces after it.
        if (!line.starts_with("  ")) continue;
        const std::string name = nameAt(line, 2, '_');
        if (!name.empty() && line.compare(2 + name.size(), 2, "  ") == 0) result.insert(name);
    }
    return result;
}

}  // namespace

// [SECTION] Tests

TEST(ReadmeAndHelp, TheCommandTableListsTheCommandsOfTheToolHelp) {
    const std::map<std::string, Names> readme = readmeCommands(readFile(kSourceDir / "README.md"));
    ASSERT_FALSE(readme.empty()) << "README.md has no table \"| command | what it prints |\"";
    const Names help = helpCommands(helpOf({"--help"}));
    ASSERT_FALSE(help.empty()) << "motionlab-cli --help lists no commands";
    Names inReadme;
    for (const auto& [command, options] : readme)
        inReadme.insert(command);
    EXPECT_TRUE(sameNames(inReadme, "README.md's command table", help, "motionlab-cli --help"));
}

TEST(ReadmeAndHelp, EachRowOfTheCommandTableListsTheOptionsOfTheCommandsHelp) {
    const std::map<std::string, Names> readme = readmeCommands(readFile(kSourceDir / "README.md"));
    ASSERT_FALSE(readme.empty()) << "README.md has no table \"| command | what it prints |\"";
    for (const std::string& command : helpCommands(helpOf({"--help"}))) {
        const auto row = readme.find(command);
        if (row == readme.end()) continue;  // TheCommandTableListsTheCommandsOfTheToolHelp says so
        SCOPED_TRACE(command);
        EXPECT_TRUE(sameNames(row->second, "README.md's row of " + command,
                              helpOptions(helpOf({command, "--help"})),
                              "motionlab-cli " + command + " --help"));
    }
}

TEST(ReadmeAndHelp, TheAnalyzeFieldTableNamesTheFieldsOfTheHelpAndOfTheOutput) {
    const Names readme = readmeAnalyzeFields(readFile(kSourceDir / "README.md"));
    ASSERT_FALSE(readme.empty()) << "README.md has no table \"| field | meaning |\"";
    const Names help = helpAnalyzeFields(helpOf({"analyze", "--help"}));
    EXPECT_FALSE(help.empty()) << "motionlab-cli analyze --help lists no fields";
    EXPECT_TRUE(
        sameNames(readme, "README.md's analyze field table", help, "motionlab-cli analyze --help"));

    const Output r =
        runCli({"analyze", (kSourceDir / "presets" / "two-poses.json").string(), "--samples", "2"});
    ASSERT_EQ(r.exitCode, 0);
    const nlohmann::json doc = nlohmann::json::parse(r.out);
    ASSERT_TRUE(doc.is_object()) << r.out;
    Names printed;
    for (auto it = doc.begin(); it != doc.end(); ++it)
        printed.insert(it.key());
    EXPECT_TRUE(
        sameNames(readme, "README.md's analyze field table", printed, "the object analyze prints"));
}
