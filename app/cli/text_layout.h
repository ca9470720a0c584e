#pragma once
// Plain-text layout for what the CLI prints to people: tables in aligned columns and
// paragraphs wrapped to a width.

#include <string>
#include <vector>

namespace cli {

// `text` with its lines broken at spaces so that none is longer than `width` (a longer word
// stays whole on a line of its own); the lines it had stay lines.
std::string wrapText(const std::string& text, std::size_t width);

// Rows of cells printed in columns as wide as their widest cell. A row may have fewer cells
// than there are columns: its last cell then runs on as it is (an error message in place of
// a row's figures) and does not widen its column. No line ends in spaces.
class TextTable {
public:
    enum class Align { Left, Right };
    struct Column {
        Align align = Align::Left;
        int gap = 1;  // spaces before the column (none before the first)
    };

    explicit TextTable(std::vector<Column> columns) : m_columns(std::move(columns)) {}
    void addRow(std::vector<std::string> cells) { m_rows.push_back(std::move(cells)); }
    // Every row, one line each, each ending in '\n'.
    std::string text() const;

private:
    std::vector<std::size_t> widths() const;
    std::vector<Column> m_columns;
    std::vector<std::vector<std::string>> m_rows;
};

}  // namespace cli
