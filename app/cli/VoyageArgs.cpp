#include "cli/Commands.h"

#include "util/Error.h"

#include <filesystem>

namespace passage::cli {

using namespace passage::core;

std::string optionValue(const std::vector<std::string>& args, size_t& i)
{
    if (i + 1 >= args.size())
        throw InputError("option " + args[i] + ": missing value");
    return args[++i];
}

void refuseVoyageCommandArgument(const std::string& s)
{
    if (!s.empty() && s[0] == '-')
        throw InputError("unknown option '" + s + "'; see passage-cli --help");
    throw InputError("unexpected argument '" + s + "': only one voyage file may be given");
}

namespace {

/// Whether the argument after `rest` is the value of the option before it:
/// after --json OUT it is, after a flag such as --quiet it is not.
bool followsAnOptionTakingAValue(const std::vector<std::string>& rest)
{
    if (rest.empty() || rest.back().empty() || rest.back()[0] != '-')
        return false;
    return rest.back() != "--quiet" && rest.back() != "-q";
}

} // namespace

VoyageArgs takeVoyageArgs(std::vector<std::string>& args)
{
    VoyageArgs a;
    std::vector<std::string> rest;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& s = args[i];
        if (s == "--strategy")
            a.strategies.push_back(optionValue(args, i));
        else if (s == "--set")
            a.settings.push_back(optionValue(args, i));
        else if (s == "--preset")
            a.preset = optionValue(args, i);
        else if (!s.empty() && s[0] != '-' && a.voyageFile.empty() && !followsAnOptionTakingAValue(rest))
            a.voyageFile = s;
        else
            rest.push_back(s);
    }
    if (!a.voyageFile.empty() && !a.preset.empty())
        throw InputError("give either a voyage file or --preset, not both");
    args = rest;
    return a;
}

Voyage loadVoyage(const VoyageArgs& a)
{
    nlohmann::json doc;
    std::string where;
    std::string baseDirectory;
    if (!a.voyageFile.empty()) {
        doc = readVoyageFile(a.voyageFile);
        where = "voyage file '" + a.voyageFile + "'";
        baseDirectory = std::filesystem::absolute(a.voyageFile).parent_path().string();
    } else {
        const std::string preset = a.preset.empty() ? "paper" : a.preset;
        doc = voyagePresetJson(preset);
        where = "preset '" + preset + "'";
    }
    for (const auto& s : a.settings)
        applySetting(doc, s);
    if (!a.strategies.empty())
        doc["strategies"] = a.strategies;
    Voyage v = voyageFromJson(doc, where);
    v.baseDirectory = baseDirectory;
    return v;
}

} // namespace passage::cli
