#include "app/cli/text_layout.h"

#include <algorithm>
#include <sstream>

namespace cli {
namespace {

// One line (no '\n' in it) wrapped; the lines after the first keep its indentation.
std::string wrapLine(const std::string& line, std::size_t width) {
    const std::size_t firstWord = line.find_first_not_of(' ');
    if (firstWord == std::string::npos) return line;
    const std::string indent(firstWord, ' ');
    std::istringstream words(line.substr(firstWord));
    std::string out = indent, word;
    std::size_t length = indent.size();
    bool lineEmpty = true;
    while (words >> word) {
        if (!lineEmpty && length + 1 + word.size() > width) {
            out += "\n" + indent;
            length = indent.size();
            lineEmpty = true;
        }
        if (!lineEmpty) {
            out += ' ';
            ++length;
        }
        out += word;
        length += word.size();
        lineEmpty = false;
    }
    return out;
}

}  // namespace

std::string wrapText(const std::string& text, std::size_t width) {
    std::string out;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t end = std::min(text.find('\n', start), text.size());
        out += wrapLine(text.substr(start, end - start), width);
        if (end < text.size()) out += '\n';
        start = end + 1;
    }
    return out;
}

std::vector<std::size_t> TextTable::widths() const {
    std::vector<std::size_t> widths(m_columns.size(), 0);
    for (const std::vector<std::string>& row : m_rows)
        for (std::size_t c = 0; c < row.size() && c < widths.size(); ++c) {
            const bool runsOn = row.size() < m_columns.size() && c + 1 == row.size();
            if (!runsOn) widths[c] = std::max(widths[c], row[c].size());
        }
    return widths;
}

std::string TextTable::text() const {
    const std::vector<std::size_t> width = widths();
    std::string out;
    for (const std::vector<std::string>& row : m_rows) {
        std::string line;
        for (std::size_t c = 0; c < row.size(); ++c) {
            const bool last = c + 1 == row.size();
            const bool runsOn = last && row.size() < m_columns.size();
            const Column column = c < m_columns.size() ? m_columns[c] : Column{};
            if (c > 0) line.append(static_cast<std::size_t>(column.gap), ' ');
            const std::size_t pad = runsOn || c >= width.size() || row[c].size() >= width[c]
                                        ? 0
                                        : width[c] - row[c].size();
            if (column.align == Align::Right) line.append(pad, ' ');
            line += row[c];
            if (column.align == Align::Left && !last) line.append(pad, ' ');
        }
        while (!line.empty() && line.back() == ' ') line.pop_back();
        out += line + '\n';
    }
    return out;
}

}  // namespace cli
