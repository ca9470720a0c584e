#include "app/cli/command_line.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <map>
#include <memory>

#include "app/cli/suggest.h"
#include "app/cli/text_layout.h"

namespace cli {
namespace {

constexpr std::size_t kHelpWidth = 80;
constexpr std::size_t kOptionColumn = 26;  // where the options' descriptions start

// CLI11's help layout with the command's own summary, usage lines and notes, and option
// descriptions wrapped to the terminal's customary 80 columns.
class SpecFormatter : public CLI::Formatter {
public:
    explicit SpecFormatter(const CommandSpec& spec) : m_spec(spec) {
        column_width(kOptionColumn);
        label("Positionals", "Arguments");
    }
    std::string make_description(const CLI::App*) const override {
        return wrapText("skinspect-cli " + m_spec.name + ": " + m_spec.summary, kHelpWidth) +
               "\n\n";
    }
    std::string make_usage(const CLI::App*, std::string) const override {
        return usageText(m_spec);
    }
    std::string make_option_desc(const CLI::Option* option) const override {
        return wrapText(option->get_description(), kHelpWidth - kOptionColumn);
    }
    std::string make_footer(const CLI::App*) const override {
        return m_spec.notes.empty() ? "" : wrapText(m_spec.notes, kHelpWidth) + "\n";
    }

private:
    const CommandSpec& m_spec;
};

// The CLI11 parser of one command, with where it puts what it reads.
struct Parser {
    CLI::App app;
    std::vector<std::string> positional;
    std::map<std::string, CLI::Option*> valued;  // by name, without the dashes
    std::map<std::string, bool> switches;        // stable addresses: CLI11 writes into them

    explicit Parser(const CommandSpec& spec) : app(spec.summary, "skinspect-cli " + spec.name) {
        app.formatter(std::make_shared<SpecFormatter>(spec));
        app.set_help_flag("-h,--help", "Print this help and exit.");
        app.allow_extras();  // unknown options are reported here, with a suggestion
        if (!spec.positional.empty())
            app.add_option(spec.positional, positional, spec.positionalHelp)->type_name("");
        for (const OptionSpec& o : spec.options) {
            const std::string flag = std::string("--") + o.name;
            if (o.valueName)
                // Every occurrence is kept, to refuse a second one with a message of our own.
                valued[o.name] = app.add_option(flag, o.help)
                                     ->type_name(o.valueName)
                                     ->expected(1)
                                     ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
            else
                app.add_flag(flag, switches[o.name], o.help);
        }
    }
};

// "-x", "--name" and "--name=value" (not "-1", a negative number where CLI11 expects none).
bool looksLikeOption(const std::string& arg) {
    if (arg.size() < 2 || arg[0] != '-' || arg == "--") return false;
    return arg[1] == '-' || !(arg[1] >= '0' && arg[1] <= '9');
}

std::string unknownOption(const CommandSpec& spec, const std::string& arg) {
    std::string name = arg.substr(0, arg.find('='));
    name.erase(0, name.find_first_not_of('-'));
    std::vector<std::string> known;
    for (const OptionSpec& o : spec.options) known.push_back(o.name);
    known.push_back("help");
    return "unknown option " + arg.substr(0, arg.find('=')) + didYouMean(name, known, "--");
}

// "option --name needs a value (VALUE)" when the last argument is a valued option: the
// one way one lacks its value, as CLI11 takes whatever follows it.
std::optional<std::string> missingValue(const CommandSpec& spec,
                                        const std::vector<std::string>& args) {
    if (args.empty()) return std::nullopt;
    for (const OptionSpec& o : spec.options)
        if (o.valueName && args.back() == std::string("--") + o.name)
            return "option " + args.back() + " needs a value (" + o.valueName + ")";
    return std::nullopt;
}

// Moves what CLI11 read into `options`; the error of the first thing it refuses, else empty.
std::string collect(const CommandSpec& spec, const Parser& parser, Options& options) {
    options.positional = parser.positional;
    for (const std::string& extra : parser.app.remaining()) {
        if (looksLikeOption(extra)) return unknownOption(spec, extra);
        if (extra != "--") options.positional.push_back(extra);
    }
    for (const auto& [name, option] : parser.valued) {
        const std::vector<std::string>& given = option->results();
        if (given.size() > 1) return "option --" + name + " given twice";
        if (given.size() == 1) options.values[name] = given.front();
    }
    for (const auto& [name, on] : parser.switches)
        if (on) options.flags.insert(name);
    return {};
}

}  // namespace

std::string usageText(const CommandSpec& spec) {
    std::string text = "usage: ";
    for (const char c : spec.usage)
        text += c == '\n' ? std::string("\n       ") : std::string(1, c);
    return text + "\n";
}

std::string commandHelp(const CommandSpec& spec) {
    Parser parser(spec);
    return parser.app.help();
}

int usageError(const CommandSpec& spec, const std::string& message) {
    std::string text = message;
    while (!text.empty() && text.back() == '\n') text.pop_back();
    std::fprintf(stderr, "skinspect-cli %s: %s\n%s(skinspect-cli %s --help lists every option)\n",
                 spec.name.c_str(), text.c_str(), usageText(spec).c_str(), spec.name.c_str());
    return 2;
}

TopLevelArgs parseTopLevel(const std::vector<std::string>& args) {
    TopLevelArgs top;
    CLI::App app("skinspect-cli", "skinspect-cli");
    app.set_help_flag();  // the top-level help is the caller's
    app.add_flag("-h,--help", top.help);
    app.add_flag("--version", top.version);
    app.prefix_command();  // the command's own arguments are the command's to parse
    app.allow_extras();
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    try {
        app.parse(reversed);
    } catch (const CLI::ParseError& e) {
        top.error = e.what();
        return top;
    }
    std::vector<std::string> rest = app.remaining();
    if (!rest.empty() && rest.front() == "--") rest.erase(rest.begin());
    if (!rest.empty() && looksLikeOption(rest.front())) {
        std::string name = rest.front().substr(0, rest.front().find('='));
        top.error = "unknown option " + name;
        name.erase(0, name.find_first_not_of('-'));
        top.error += didYouMean(name, {"help", "version"}, "--");
        return top;
    }
    if (!rest.empty()) {
        top.command = rest.front();
        top.commandArgs.assign(rest.begin() + 1, rest.end());
    }
    return top;
}

std::optional<int> parseCommandLine(const CommandSpec& spec, const std::vector<std::string>& args,
                                    Options& options) {
    Parser parser(spec);
    std::vector<std::string> reversed(args.rbegin(), args.rend());  // as CLI11 takes them
    try {
        parser.app.parse(reversed);
    } catch (const CLI::CallForHelp&) {
        std::fputs(parser.app.help().c_str(), stdout);
        return 0;
    } catch (const CLI::ParseError& e) {
        return usageError(spec, missingValue(spec, args).value_or(e.what()));
    }
    options = Options{};
    if (const std::string error = collect(spec, parser, options); !error.empty())
        return usageError(spec, error);
    return std::nullopt;
}

}  // namespace cli
