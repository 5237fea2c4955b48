#include "panels/PanelWords.h"

#include "map/MapStyle.h"
#include "strategy/Strategy.h"

#include <QRegularExpression>

#include <algorithm>

namespace passage::ui {

const std::vector<PanelField>& panelFields()
{
    // Labels and boxes as VoyagePanel builds them; a test checks that each
    // label is a field, checkbox or list of the panel, in its box.
    static const std::vector<PanelField> fields = {
        {"time_limit_h", "Time limit", "Voyage"},
        // The solver's reasons say "time limit 100.0 h cannot be met" in words.
        {"time limit", "Time limit", "Voyage"},
        {"departure_time", "Departure", "Weather and limits"},
        {"speed_kn.min", "Speed min", "Speed and rpm"},
        {"speed_kn.max", "Speed max", "Speed and rpm"},
        {"speed_kn.step", "Speed step", "Speed and rpm"},
        {"rpm.min", "rpm min", "Speed and rpm"},
        {"rpm.max", "rpm max", "Speed and rpm"},
        {"rpm.step", "rpm step", "Speed and rpm"},
        {"ship.extrapolate", "Extrapolate the ship's curves", "Speed and rpm", true},
        {"ship.lpp_m", "Length Lpp", "Ship"},
        {"lpp_m", "Length Lpp", "Ship"},
        {"ship.beam_m", "Beam", "Ship"},
        {"beam_m", "Beam", "Ship"},
        {"ship.draught_m", "Draught", "Ship"},
        {"draught_m", "Draught", "Ship"},
        {"ship.block_coefficient", "Block coefficient", "Ship"},
        {"ship.propeller_diameter_m", "Propeller diameter", "Ship"},
        {"ship.wake_fraction", "Wake fraction", "Ship"},
        {"sfoc_g_per_kwh", "SFOC", "Ship"},
        {"grid.stages", "Stages", "Grid"},
        {"grid.lateral_nodes", "Lateral nodes", "Grid"},
        {"grid.lateral_spacing_nm", "Lateral spacing", "Grid"},
        {"grid.max_lateral_step", "Max lateral step", "Grid"},
        {"lateral_nodes", "Lateral nodes", "Grid"},
        {"lateral_spacing_nm", "Lateral spacing", "Grid"},
        {"max_lateral_step", "Max lateral step", "Grid"},
        {"speed_loss.cform_k", "C_form K", "Model"},
        {"speed_loss.weather_direction", "Weather from", "Model"},
        {"speed_loss.clip_gain", "No speed gain from weather", "Model", true},
        {"environment.bn_angle_unit", "BN angle unit", "Model"},
        {"environment.current_speed_mps", "Current speed", "Model"},
        {"environment.samples_per_leg", "Samples per leg", "Model"},
        {"samples_per_leg", "Samples per leg", "Model"},
        {"current_model", "Current model", "Model"},
        {"power_model", "Power model", "Model"},
        {"environment.source", "Environment", "Weather and limits"},
        {"environment.files", "Files", "Weather and limits"},
        {"environment.bn_from", "BN from", "Weather and limits"},
        {"environment.outside_forecast", "Hold the forecast outside its valid times", "Weather and limits", true},
        {"outside_forecast", "Hold the forecast outside its valid times", "Weather and limits", true},
        {"land_safety_distance_nm", "Distance off the coast", "Weather and limits"},
        {"limits.max_beaufort", "Max Beaufort", "Weather and limits"},
        {"limits.max_wave_height_m", "Max wave height", "Weather and limits"},
        {"max_beaufort", "Max Beaufort", "Weather and limits"},
        {"max_wave_height_m", "Max wave height", "Weather and limits"},
        {"sea_route.closed", "Closed to the route", "Sea route"},
    };
    return fields;
}

namespace {

QString text(std::string_view s)
{
    return QString::fromUtf8(s.data(), qsizetype(s.size()));
}

/// Any key of the table, longest first so "grid.lateral_nodes" wins over
/// "lateral_nodes"; not inside a longer word or key.
const QRegularExpression& keyPattern()
{
    static const QRegularExpression re = [] {
        std::vector<QString> keys;
        for (const PanelField& f : panelFields())
            keys.push_back(QRegularExpression::escape(text(f.key)));
        std::sort(keys.begin(), keys.end(), [](const QString& a, const QString& b) { return a.size() > b.size(); });
        QStringList alternatives(keys.begin(), keys.end());
        return QRegularExpression(QStringLiteral("(?<![\\w.])(%1)(?![\\w])").arg(alternatives.join(QLatin1Char('|'))));
    }();
    return re;
}

const PanelField* fieldOf(const QString& key)
{
    for (const PanelField& f : panelFields())
        if (text(f.key) == key)
            return &f;
    return nullptr;
}

/// One key found in the message: where, which field, and where its value
/// (" 5.0", " 4.0 m") ends, if one follows.
struct KeyMatch {
    qsizetype start = 0;
    qsizetype end = 0;        ///< after the key and its value
    const PanelField* field = nullptr;
};

std::vector<KeyMatch> keyMatches(const QString& message)
{
    // Anchored at the key's end by the match option ("^" would mean the message's start).
    static const QRegularExpression value(QStringLiteral(" -?\\d+(\\.\\d+)?( ?(nm|kn|rpm|BN|m|h|%)(?![\\w]))?"));
    std::vector<KeyMatch> matches;
    for (QRegularExpressionMatchIterator it = keyPattern().globalMatch(message); it.hasNext();) {
        const QRegularExpressionMatch m = it.next();
        KeyMatch k{m.capturedStart(1), m.capturedEnd(1), fieldOf(m.captured(1))};
        const QRegularExpressionMatch v =
            value.match(message, k.end, QRegularExpression::NormalMatch, QRegularExpression::AnchorAtOffsetMatchOption);
        if (v.hasMatch())
            k.end = v.capturedEnd(0);
        matches.push_back(k);
    }
    return matches;
}

/// Whether two keys are listed together: only ", ", " or ", " and " between.
bool joined(const QString& message, const KeyMatch& a, const KeyMatch& b)
{
    static const QRegularExpression joiner(QStringLiteral("^(,? (or|and) |, )$"));
    return joiner.match(message.mid(a.end, b.start - a.end)).hasMatch();
}

QString labelOf(const PanelField& f)
{
    return f.checkbox ? QStringLiteral("“%1”").arg(text(f.label)) : text(f.label);
}

QString keysInPanelWords(const QString& message)
{
    const std::vector<KeyMatch> matches = keyMatches(message);
    QString out;
    qsizetype at = 0;
    for (std::size_t i = 0; i < matches.size(); ++i) {
        const KeyMatch& k = matches[i];
        out += message.mid(at, k.start - at) + labelOf(*k.field);
        const qsizetype keyEnd = k.start + qsizetype(k.field->key.size());
        out += message.mid(keyEnd, k.end - keyEnd);
        at = k.end;
        // The box once after a run of keys listed together from one box.
        const bool runGoesOn = i + 1 < matches.size() && joined(message, k, matches[i + 1])
                               && matches[i + 1].field->box == k.field->box;
        if (!runGoesOn)
            out += QStringLiteral(" in the %1 box").arg(text(k.field->box));
    }
    return out + message.mid(at);
}

QString strategiesInPanelWords(QString message, bool baseRouteIsGreatCircle)
{
    // Longest names first: "great-circle-fixed-rpm" before "fixed-rpm".
    std::vector<std::string_view> names;
    for (const core::StrategyInfo& info : core::kStrategies)
        names.push_back(info.name);
    std::sort(names.begin(), names.end(), [](std::string_view a, std::string_view b) { return a.size() > b.size(); });
    for (std::string_view name : names) {
        const QRegularExpression re(QStringLiteral("(?<![\\w-])%1(?![\\w-])").arg(QRegularExpression::escape(text(name))));
        message.replace(re, MapStyle::strategyLabel(std::string(name), baseRouteIsGreatCircle));
    }
    return message;
}

} // namespace

QString inPanelWords(const std::string& message, bool baseRouteIsGreatCircle)
{
    return strategiesInPanelWords(keysInPanelWords(QString::fromStdString(message)), baseRouteIsGreatCircle);
}

} // namespace passage::ui
