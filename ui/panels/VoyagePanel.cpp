#include "panels/VoyagePanel.h"

#include "panels/TypedDateTimeEdit.h"

#include "util/UtcTime.h"
#include "geo/Geodesy.h"
#include "map/MapStyle.h"
#include "util/Error.h"
#include "ship/FittedRangeCheck.h"

#include <QDir>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QVBoxLayout>

namespace passage::ui {

namespace {

/// Whether two voyage documents say the same: numbers equal to a part in
/// 10⁶ (the panel's fields round), the port names and the preset name aside.
bool sameSettings(const nlohmann::json& a, const nlohmann::json& b)
{
    if (a.is_number() && b.is_number()) {
        const double x = a.get<double>(), y = b.get<double>();
        return std::abs(x - y) <= 1e-6 * std::max({1.0, std::abs(x), std::abs(y)});
    }
    if (a.is_object() && b.is_object()) {
        const auto skipped = [](const std::string& key) { return key == "preset" || key == "name"; };
        for (const auto& [key, value] : a.items())
            if (!skipped(key) && (!b.contains(key) || !sameSettings(value, b.at(key))))
                return false;
        for (const auto& [key, value] : b.items())
            if (!skipped(key) && !a.contains(key))
                return false;
        return true;
    }
    if (a.is_array() && b.is_array()) {
        if (a.size() != b.size())
            return false;
        for (std::size_t i = 0; i < a.size(); ++i)
            if (!sameSettings(a[i], b[i]))
                return false;
        return true;
    }
    return a == b;
}

/// The presets as core reads them, once.
const std::vector<std::pair<std::string, nlohmann::json>>& presetDocuments()
{
    static const std::vector<std::pair<std::string, nlohmann::json>> documents = [] {
        std::vector<std::pair<std::string, nlohmann::json>> d;
        for (const std::string& name : core::voyagePresetNames())
            d.emplace_back(name, core::voyageToJson(core::voyageFromJson(core::voyagePresetJson(name), name)));
        return d;
    }();
    return documents;
}


template <typename Enum>
void selectData(QComboBox* box, Enum value)
{
    box->setCurrentIndex(std::max(0, box->findData(int(value))));
}

template <typename Enum>
Enum dataOf(const QComboBox* box)
{
    return Enum(box->currentData().toInt());
}

/// Combos as wide as the panel allows, not as their longest item, so the
/// panel fits its dock.
void narrow(QComboBox* box)
{
    box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    box->setMinimumContentsLength(10);
}

void addItems(QComboBox* box, std::initializer_list<std::pair<const char*, int>> items)
{
    for (const auto& [label, value] : items)
        box->addItem(QString::fromUtf8(label), value);
}

} // namespace

VoyagePanel::VoyagePanel(const core::PortList& ports, QWidget* parent)
    : QWidget(parent)
    , ports_(ports)
{
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(4, 4, 4, 4);
    auto* scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    auto* content = new QWidget(scroll);
    auto* column = new QVBoxLayout(content);
    column->setContentsMargins(0, 0, 0, 0);
    column->addWidget(buildVoyageBox());
    seaRoute_ = new SeaRouteBox(ports_);
    connect(seaRoute_, &SeaRouteBox::edited, this, [this] {
        if (!loading_)
            emit edited();
    });
    column->addWidget(seaRoute_);
    column->addWidget(buildWeatherBox());
    column->addWidget(buildRangesBox());
    column->addWidget(buildShipBox());
    column->addWidget(buildGridBox());
    column->addWidget(buildModelBox());
    column->addStretch(1);
    scroll->setWidget(content);
    outer->addWidget(scroll, 1);

    message_ = new QLabel(this);
    message_->setWordWrap(true);
    message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    message_->setObjectName(QStringLiteral("voyageMessage"));
    outer->addWidget(message_);
    progress_ = new QProgressBar(this);
    progress_->setRange(0, 1000);
    progress_->setValue(0);
    progress_->setTextVisible(true);
    progress_->setFormat(QStringLiteral("Ready"));
    outer->addWidget(progress_);
    auto* buttons = new QHBoxLayout;
    optimise_ = new QPushButton(QStringLiteral("Optimise"), this);
    optimise_->setObjectName(QStringLiteral("optimiseButton"));
    optimise_->setToolTip(QStringLiteral("Solve the selected strategies (Ctrl+R)"));
    optimise_->setDefault(true);
    cancel_ = new QPushButton(QStringLiteral("Cancel"), this);
    cancel_->setObjectName(QStringLiteral("cancelButton"));
    cancel_->setToolTip(QStringLiteral("Stop the running optimisation (Esc)"));
    cancel_->setEnabled(false);
    buttons->addWidget(optimise_, 1);
    buttons->addWidget(cancel_);
    outer->addLayout(buttons);

    connect(optimise_, &QPushButton::clicked, this, &VoyagePanel::optimiseRequested);
    connect(cancel_, &QPushButton::clicked, this, &VoyagePanel::cancelRequested);
    for (auto& [name, f] : fields_)
        connect(f, &QLineEdit::textEdited, this, [this] {
            if (!loading_)
                emit edited();
        });
}

NumberField* VoyagePanel::addField(QFormLayout* form, const QString& label, const QString& unit, double min,
                                   double max, int decimals)
{
    auto* field = new NumberField(label, unit, min, max, decimals);
    auto* row = new QWidget;
    auto* h = new QHBoxLayout(row);
    h->setContentsMargins(0, 0, 0, 0);
    h->addWidget(field);
    h->addWidget(new QLabel(unit));
    h->addStretch(1);
    form->addRow(label, row);
    fields_[label] = field;
    return field;
}

QComboBox* VoyagePanel::addCombo(QFormLayout* form, const QString& label, const QStringList& items)
{
    auto* box = new QComboBox;
    narrow(box);
    box->addItems(items);
    box->setAccessibleName(label);
    form->addRow(label, box);
    connect(box, &QComboBox::currentIndexChanged, this, [this] {
        if (!loading_)
            emit edited();
    });
    return box;
}

NumberField* VoyagePanel::field(const QString& what) const
{
    const auto it = fields_.find(what);
    return it == fields_.end() ? nullptr : it->second;
}

QWidget* VoyagePanel::buildVoyageBox()
{
    auto* box = new QGroupBox(QStringLiteral("Voyage"));
    auto* form = new QFormLayout(box);
    preset_ = new QComboBox;
    narrow(preset_);
    for (const std::string& name : core::voyagePresetNames())
        preset_->addItem(QString::fromStdString(name));
    preset_->setToolTip(QStringLiteral("Start from a built-in voyage (model.md §10)"));
    form->addRow(QStringLiteral("Preset"), preset_);
    connect(preset_, &QComboBox::activated, this, [this] {
        if (preset_->currentText() != kCustomPreset)
            emit presetRequested(preset_->currentText());
    });

    departure_ = new PositionEditor(QStringLiteral("Departure"), ports_);
    arrival_ = new PositionEditor(QStringLiteral("Arrival"), ports_);
    form->addRow(QStringLiteral("Departure"), departure_);
    form->addRow(QStringLiteral("Arrival"), arrival_);
    for (PositionEditor* e : {departure_, arrival_}) {
        connect(e, &PositionEditor::edited, this, [this] {
            if (!loading_)
                emit edited();
        });
        // The NumberFields of the editors are found by their names too.
        fields_[e->latitudeField()->what()] = e->latitudeField();
        fields_[e->longitudeField()->what()] = e->longitudeField();
    }
    connect(departure_, &PositionEditor::pickRequested, this, [this] {
        arrival_->setPickArmed(false);
        emit pickRequested(true);
    });
    connect(arrival_, &PositionEditor::pickRequested, this, [this] {
        departure_->setPickArmed(false);
        emit pickRequested(false);
    });
    addField(form, QStringLiteral("Time limit"), QStringLiteral("h"), 1.0, 5000.0, 1);

    auto* strategies = new QWidget;
    auto* v = new QVBoxLayout(strategies);
    v->setContentsMargins(0, 0, 0, 0);
    v->setSpacing(1);
    for (const auto& info : core::kStrategies) {
        const std::string s(info.name);
        auto* check = new QCheckBox(QString::fromUtf8(info.label.data(), qsizetype(info.label.size())));
        check->setObjectName(QString::fromStdString(s));
        strategies_[s] = check;
        v->addWidget(check);
        connect(check, &QCheckBox::toggled, this, [this] {
            if (!loading_)
                emit edited();
        });
    }
    form->addRow(QStringLiteral("Strategies"), strategies);
    return box;
}

QWidget* VoyagePanel::buildRangesBox()
{
    auto* box = new QGroupBox(QStringLiteral("Speed and rpm"));
    auto* form = new QFormLayout(box);
    addField(form, QStringLiteral("Speed min"), QStringLiteral("kn"), 1.0, 40.0, 2);
    addField(form, QStringLiteral("Speed max"), QStringLiteral("kn"), 1.0, 40.0, 2);
    addField(form, QStringLiteral("Speed step"), QStringLiteral("kn"), 0.01, 10.0, 2);
    addField(form, QStringLiteral("rpm min"), QStringLiteral("rpm"), 1.0, 300.0, 1);
    addField(form, QStringLiteral("rpm max"), QStringLiteral("rpm"), 1.0, 300.0, 1);
    addField(form, QStringLiteral("rpm step"), QStringLiteral("rpm"), 0.05, 50.0, 2);
    extrapolate_ = new QCheckBox(QStringLiteral("Extrapolate the ship's curves"));
    extrapolate_->setObjectName(QStringLiteral("extrapolateShip"));
    extrapolate_->setToolTip(QStringLiteral(
        "Plan with rpm or speeds outside the ranges the ship's curves were fitted over (ship.extrapolate); "
        "the results' notes then say they are extrapolated"));
    form->addRow(extrapolate_);
    connect(extrapolate_, &QCheckBox::toggled, this, [this] {
        if (!loading_)
            emit edited();
    });
    return box;
}

QWidget* VoyagePanel::buildShipBox()
{
    auto* box = new QGroupBox(QStringLiteral("Ship"));
    auto* form = new QFormLayout(box);
    shipPreset_ = new QComboBox;
    narrow(shipPreset_);
    for (const std::string& name : core::shipPresetNames())
        shipPreset_->addItem(QString::fromStdString(name));
    form->addRow(QStringLiteral("Preset"), shipPreset_);
    connect(shipPreset_, &QComboBox::activated, this, [this] {
        try {
            core::Voyage v = base_;
            v.ship = core::shipPreset(shipPreset_->currentText().toStdString());
            const auto keep = voyage();
            if (keep) {
                v = *keep;
                v.ship = core::shipPreset(shipPreset_->currentText().toStdString());
            }
            setVoyage(v);
            emit edited();
        } catch (const std::exception& e) {
            showMessage(QString::fromStdString(e.what()), true);
        }
    });
    addField(form, QStringLiteral("Length Lpp"), QStringLiteral("m"), 20.0, 500.0, 1);
    addField(form, QStringLiteral("Beam"), QStringLiteral("m"), 2.0, 80.0, 1);
    addField(form, QStringLiteral("Draught"), QStringLiteral("m"), 0.5, 30.0, 2);
    addField(form, QStringLiteral("Block coefficient"), QString(), 0.3, 0.95, 3);
    addField(form, QStringLiteral("Displacement"), QStringLiteral("m³"), 100.0, 1e6, 0);
    addField(form, QStringLiteral("Propeller diameter"), QStringLiteral("m"), 0.5, 15.0, 2);
    addField(form, QStringLiteral("Wake fraction"), QString(), 0.0, 0.8, 3);
    addField(form, QStringLiteral("SFOC"), QStringLiteral("g/kWh"), 50.0, 400.0, 1);
    return box;
}

QWidget* VoyagePanel::buildGridBox()
{
    auto* box = new QGroupBox(QStringLiteral("Grid"));
    auto* form = new QFormLayout(box);
    NumberField* stages = addField(form, QStringLiteral("Stages"), QString(), 2, 1000, 0);
    NumberField* lateral = addField(form, QStringLiteral("Lateral nodes"), QStringLiteral("per side"), 0, 200, 0);
    NumberField* spacing = addField(form, QStringLiteral("Lateral spacing"), QStringLiteral("nm"), 0.5, 500.0, 1);
    addField(form, QStringLiteral("Max lateral step"), QStringLiteral("nodes"), 0, 50, 0);
    // Left empty, a figure is chosen from the length of the route.
    for (NumberField* f : {stages, lateral, spacing}) {
        f->setOptional(true);
        f->setPlaceholderText(QStringLiteral("from the distance"));
    }
    return box;
}

QWidget* VoyagePanel::buildModelBox()
{
    auto* box = new QGroupBox(QStringLiteral("Model (model.md)"));
    auto* form = new QFormLayout(box);
    angleUnit_ = addCombo(form, QStringLiteral("BN angle unit"), {});
    addItems(angleUnit_, {{"radians (as printed)", int(core::AngleUnit::Radians)},
                          {"degrees (smooth)", int(core::AngleUnit::Degrees)}});
    addField(form, QStringLiteral("C_form K"), QString(), 0.1, 200.0, 2);
    weatherDirection_ = addCombo(form, QStringLiteral("Weather from"), {});
    addItems(weatherDirection_, {{"head sea", int(core::WeatherDirection::Head)},
                                 {"bow sea", int(core::WeatherDirection::Bow)},
                                 {"beam sea", int(core::WeatherDirection::Beam)},
                                 {"quartering sea", int(core::WeatherDirection::Quarter)},
                                 {"following sea", int(core::WeatherDirection::Following)},
                                 {"from the data", int(core::WeatherDirection::Data)}});
    clipGain_ = new QCheckBox(QStringLiteral("No speed gain from weather"));
    form->addRow(QString(), clipGain_);
    connect(clipGain_, &QCheckBox::toggled, this, [this] {
        if (!loading_)
            emit edited();
    });
    addField(form, QStringLiteral("Current speed"), QStringLiteral("m/s"), 0.0, 5.0, 2);
    addField(form, QStringLiteral("Gyre semi-axis lon"), QStringLiteral("°"), 1.0, 180.0, 1);
    addField(form, QStringLiteral("Gyre semi-axis lat"), QStringLiteral("°"), 1.0, 90.0, 1);
    addField(form, QStringLiteral("Samples per leg"), QString(), 1, 50, 0);
    currentModel_ = addCombo(form, QStringLiteral("Current model"), {});
    addItems(currentModel_, {{"exact", int(core::CurrentModel::Exact)},
                             {"paper, linear", int(core::CurrentModel::PaperLinear)}});
    powerModel_ = addCombo(form, QStringLiteral("Power model"), {});
    addItems(powerModel_, {{"propeller (all strategies)", int(core::PowerModel::Propeller)},
                           {"paper eq. 27 for fixed speed", int(core::PowerModel::Paper)}});
    search_ = addCombo(form, QStringLiteral("Search"), {});
    addItems(search_, {{"time buckets, proven within the gap", int(core::SearchKind::Buckets)},
                       {"A* (admissible)", int(core::SearchKind::AStar)},
                       {"Dijkstra", int(core::SearchKind::Dijkstra)},
                       {"paper's A*", int(core::SearchKind::PaperAStar)}});
    return box;
}

QWidget* VoyagePanel::buildWeatherBox()
{
    auto* box = new QGroupBox(QStringLiteral("Weather and limits"));
    auto* form = new QFormLayout(box);
    environmentSource_ = addCombo(form, QStringLiteral("Environment"), {});
    environmentSource_->addItem(QStringLiteral("Paper's analytic field"), QStringLiteral("paper"));
    environmentSource_->addItem(QStringLiteral("Calm sea"), QStringLiteral("calm"));
    environmentSource_->addItem(QStringLiteral("Forecast files"), QStringLiteral("files"));
    environmentSource_->setObjectName(QStringLiteral("environmentSource"));
    connect(environmentSource_, &QComboBox::currentIndexChanged, this, [this] {
        if (!loading_)
            followSourceWithDirection();
        updateEnvironmentControls();
    });

    forecastFiles_ = new QListWidget;
    forecastFiles_->setObjectName(QStringLiteral("forecastFiles"));
    forecastFiles_->setAccessibleName(QStringLiteral("Forecast files"));
    forecastFiles_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    forecastFiles_->setTextElideMode(Qt::ElideMiddle);
    forecastFiles_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    forecastFiles_->setMaximumHeight(4 * forecastFiles_->fontMetrics().height() + 10);
    forecastFiles_->setToolTip(QStringLiteral("GRIB1, GRIB2 or NetCDF files: wind, waves and currents may each come "
                                              "from a different file. Drop files on the window to add them."));
    auto* filesRow = new QWidget;
    auto* filesLayout = new QVBoxLayout(filesRow);
    filesLayout->setContentsMargins(0, 0, 0, 0);
    filesLayout->addWidget(forecastFiles_);
    auto* buttons = new QHBoxLayout;
    auto* add = new QPushButton(QStringLiteral("Add…"));
    add->setObjectName(QStringLiteral("addForecast"));
    add->setToolTip(QStringLiteral("Open GRIB or NetCDF forecast files (File → Open forecast files…)"));
    removeForecast_ = new QPushButton(QStringLiteral("Remove"));
    removeForecast_->setObjectName(QStringLiteral("removeForecast"));
    buttons->addWidget(add);
    buttons->addWidget(removeForecast_);
    buttons->addStretch(1);
    filesLayout->addLayout(buttons);
    form->addRow(QStringLiteral("Files"), filesRow);
    connect(add, &QPushButton::clicked, this, &VoyagePanel::addForecastRequested);
    connect(removeForecast_, &QPushButton::clicked, this, [this] {
        const auto selected = forecastFiles_->selectedItems();
        if (selected.isEmpty())
            return;
        for (QListWidgetItem* item : selected)
            delete item;
        updateEnvironmentControls();
        emit edited();
    });
    connect(forecastFiles_, &QListWidget::itemSelectionChanged, this, &VoyagePanel::updateEnvironmentControls);

    bnFrom_ = addCombo(form, QStringLiteral("BN from"), {});
    bnFrom_->addItem(QStringLiteral("wind if given, else waves"), QStringLiteral("auto"));
    bnFrom_->addItem(QStringLiteral("10 m wind"), QStringLiteral("wind"));
    bnFrom_->addItem(QStringLiteral("significant wave height"), QStringLiteral("waves"));
    bnFrom_->setToolTip(QStringLiteral("model.md §9: the Beaufort number from the wind speed or from the wave height"));

    holdForecast_ = new QCheckBox(QStringLiteral("Hold the forecast outside its valid times"));
    holdForecast_->setObjectName(QStringLiteral("holdForecast"));
    holdForecast_->setToolTip(QStringLiteral(
        "Before its first valid time and after its last, use the forecast's nearest step (outside_forecast: "
        "\"hold\"); unticked, a voyage the forecast does not cover is refused"));
    form->addRow(holdForecast_);   // the whole row: the label is long
    connect(holdForecast_, &QCheckBox::toggled, this, [this] {
        if (!loading_)
            emit edited();
    });

    auto* departureRow = new QWidget;
    auto* h = new QHBoxLayout(departureRow);
    h->setContentsMargins(0, 0, 0, 0);
    departureTimeSet_ = new QCheckBox;
    departureTimeSet_->setObjectName(QStringLiteral("departureTimeSet"));
    departureTimeSet_->setToolTip(QStringLiteral("Unticked: depart at the first time every forecast file holds"));
    departureTime_ = new TypedDateTimeEdit;
    departureTime_->setObjectName(QStringLiteral("departureTime"));
    departureTime_->setTimeSpec(Qt::UTC);
    departureTime_->setDisplayFormat(QStringLiteral("yyyy-MM-dd HH:mm"));
    departureTime_->setCalendarPopup(true);
    departureTime_->setAccessibleName(QStringLiteral("Departure time (UTC)"));
    // A typed date is taken when it is complete (Enter or leaving the
    // field), not keystroke by keystroke (TypedDateTimeEdit).
    h->addWidget(departureTimeSet_);
    h->addWidget(departureTime_, 1);
    h->addWidget(new QLabel(QStringLiteral("UTC")));
    form->addRow(QStringLiteral("Departure"), departureRow);
    connect(departureTimeSet_, &QCheckBox::toggled, this, [this] {
        updateEnvironmentControls();
        if (!loading_)
            emit edited();
    });
    connect(departureTime_, &QDateTimeEdit::dateTimeChanged, this, [this] {
        if (!loading_ && !showingImpliedDeparture_)
            emit edited();
    });

    land_ = addCombo(form, QStringLiteral("Land"), {});
    land_->setObjectName(QStringLiteral("landSource"));
    land_->addItem(QStringLiteral("Natural Earth 1:50m"), QStringLiteral("default"));
    land_->addItem(QStringLiteral("none (open sea)"), QStringLiteral("none"));
    land_->setToolTip(QStringLiteral("No grid node on land and no leg across it; a voyage file may name another "
                                     "GDAL vector file"));
    NumberField* coast = addField(form, QStringLiteral("Distance off the coast"), QStringLiteral("nm"), 0.0, 200.0, 1);
    coast->setToolTip(QStringLiteral("Safety distance: grid nodes and legs keep at least this far from land"));
    NumberField* maxBn = addField(form, QStringLiteral("Max Beaufort"), QStringLiteral("BN"), 0.0, 12.0, 1);
    NumberField* maxHs = addField(form, QStringLiteral("Max wave height"), QStringLiteral("m"), 0.0, 30.0, 1);
    for (NumberField* f : {maxBn, maxHs}) {
        f->setOptional(true);
        f->setPlaceholderText(QStringLiteral("no limit"));
    }
    maxBn->setToolTip(QStringLiteral("Legs where the Beaufort number is above this are not sailed; empty = no limit"));
    maxHs->setToolTip(QStringLiteral("Legs where the significant wave height is above this are not sailed; empty = no limit"));
    return box;
}

void VoyagePanel::updateEnvironmentControls()
{
    const QString source = environmentSource_->currentData().toString();
    const bool files = source == QLatin1String("files");
    const bool paper = source == QLatin1String("paper");
    forecastFiles_->setEnabled(files);
    removeForecast_->setEnabled(files && !forecastFiles_->selectedItems().isEmpty());
    bnFrom_->setEnabled(files);
    holdForecast_->setEnabled(files);
    departureTime_->setEnabled(departureTimeSet_->isChecked());
    angleUnit_->setEnabled(paper);
    for (const char* name : {"Current speed", "Gyre semi-axis lon", "Gyre semi-axis lat"})
        field(QString::fromUtf8(name))->setEnabled(paper);
}

QStringList VoyagePanel::forecastFiles() const
{
    QStringList paths;
    for (int i = 0; i < forecastFiles_->count(); ++i)
        paths << forecastFiles_->item(i)->data(Qt::UserRole).toString();
    return paths;
}

void VoyagePanel::addForecastFiles(const QStringList& paths)
{
    const QStringList have = forecastFiles();
    for (const QString& path : paths) {
        const QString absolute = QFileInfo(path).absoluteFilePath();
        if (have.contains(absolute))
            continue;
        auto* item = new QListWidgetItem(QFileInfo(absolute).fileName(), forecastFiles_);
        item->setData(Qt::UserRole, absolute);
        item->setToolTip(QDir::toNativeSeparators(absolute));
    }
    const QSignalBlocker block(environmentSource_);
    environmentSource_->setCurrentIndex(environmentSource_->findData(QStringLiteral("files")));
    followSourceWithDirection();
    updateEnvironmentControls();
}

VoyagePanel::ForecastState VoyagePanel::forecastState() const
{
    return {forecastFiles(), environmentSource_->currentIndex(), weatherDirection_->currentIndex()};
}

void VoyagePanel::setForecastState(const ForecastState& state)
{
    const QSignalBlocker blockSource(environmentSource_);
    const QSignalBlocker blockDirection(weatherDirection_);
    forecastFiles_->clear();
    for (const QString& path : state.files) {
        auto* item = new QListWidgetItem(QFileInfo(path).fileName(), forecastFiles_);
        item->setData(Qt::UserRole, path);
        item->setToolTip(QDir::toNativeSeparators(path));
    }
    environmentSource_->setCurrentIndex(state.sourceIndex);
    weatherDirection_->setCurrentIndex(state.weatherDirectionIndex);
    updateEnvironmentControls();
}

QString VoyagePanel::presetOf(const core::Voyage& v)
{
    const nlohmann::json doc = core::voyageToJson(v);
    for (const auto& [name, preset] : presetDocuments())
        if (sameSettings(doc, preset))
            return QString::fromStdString(name);
    return {};
}

void VoyagePanel::showPresetOf(const core::Voyage& v)
{
    const QString name = presetOf(v);
    const int custom = preset_->findText(kCustomPreset);
    const QSignalBlocker block(preset_);
    if (!name.isEmpty()) {
        preset_->setCurrentIndex(preset_->findText(name));
        if (custom >= 0)
            preset_->removeItem(custom);
        return;
    }
    if (custom < 0)
        preset_->addItem(kCustomPreset);
    preset_->setCurrentIndex(preset_->findText(kCustomPreset));
}

void VoyagePanel::setDepartureWarning(const QString& why)
{
    departureTime_->setProperty("warning", why);
    departureTime_->setStyleSheet(why.isEmpty() ? QString()
                                                : QStringLiteral("QDateTimeEdit { background: #ffe9c2; border: 1px solid #c07000; }"));
    departureTime_->setToolTip(why.isEmpty() ? QStringLiteral("Departure time, UTC") : why);
}

void VoyagePanel::showImpliedDeparture(std::optional<core::UtcSeconds> departure_utc)
{
    if (departureTimeSet_->isChecked())
        return;
    showingImpliedDeparture_ = true;
    if (departure_utc) {
        departureTime_->setDateTime(QDateTime::fromSecsSinceEpoch(*departure_utc, Qt::UTC));
        departureTime_->setToolTip(QStringLiteral("Departing at the start of the forecast; tick to choose another time"));
    } else {
        departureTime_->setToolTip(QStringLiteral("No departure time: the field does not move with time"));
    }
    showingImpliedDeparture_ = false;
}

void VoyagePanel::setHoldForecast(bool hold)
{
    const QSignalBlocker block(holdForecast_);
    holdForecast_->setChecked(hold);
}

void VoyagePanel::followSourceWithDirection()
{
    // model.md §3: real data give the direction the weather comes from; the
    // analytic fields have none, and the presets sail them in head seas.
    const bool files = environmentSource_->currentData().toString() == QLatin1String("files");
    const auto direction = dataOf<core::WeatherDirection>(weatherDirection_);
    const QSignalBlocker block(weatherDirection_);
    if (files && direction == core::WeatherDirection::Head)
        selectData(weatherDirection_, core::WeatherDirection::Data);
    else if (!files && direction == core::WeatherDirection::Data)
        selectData(weatherDirection_, core::WeatherDirection::Head);
}

void VoyagePanel::setVoyage(const core::Voyage& v)
{
    loading_ = true;
    base_ = v;
    cautions_.clear();
    const int presetIndex = preset_->findText(QString::fromStdString(v.preset));
    if (presetIndex >= 0)
        preset_->setCurrentIndex(presetIndex);
    departure_->setPort(v.departure);
    arrival_->setPort(v.arrival);
    seaRoute_->setSeaRoute(v.via, v.seaRoute.closed);
    field(QStringLiteral("Time limit"))->setValue(v.timeLimit_h);
    const std::vector<core::Strategy>& chosen = v.strategies;
    for (auto& [name, check] : strategies_) {
        const std::optional<core::Strategy> strategy = core::strategyFromName(name);
        check->setChecked(chosen.empty() || std::find(chosen.begin(), chosen.end(), strategy) != chosen.end());
    }
    field(QStringLiteral("Speed min"))->setValue(v.speed_kn.min);
    field(QStringLiteral("Speed max"))->setValue(v.speed_kn.max);
    field(QStringLiteral("Speed step"))->setValue(v.speed_kn.step);
    field(QStringLiteral("rpm min"))->setValue(v.rpm.min);
    field(QStringLiteral("rpm max"))->setValue(v.rpm.max);
    field(QStringLiteral("rpm step"))->setValue(v.rpm.step);
    const int shipIndex = shipPreset_->findText(QString::fromStdString(v.ship.name));
    if (shipIndex >= 0)
        shipPreset_->setCurrentIndex(shipIndex);
    field(QStringLiteral("Length Lpp"))->setValue(v.ship.lpp_m);
    field(QStringLiteral("Beam"))->setValue(v.ship.beam_m);
    field(QStringLiteral("Draught"))->setValue(v.ship.draught_m);
    field(QStringLiteral("Block coefficient"))->setValue(v.ship.blockCoefficient);
    field(QStringLiteral("Displacement"))->setValue(v.ship.displacement_m3);
    field(QStringLiteral("Propeller diameter"))->setValue(v.ship.propellerDiameter_m);
    field(QStringLiteral("Wake fraction"))->setValue(v.ship.wakeFraction);
    field(QStringLiteral("SFOC"))->setValue(v.sfoc_g_per_kWh);
    const auto asDouble = [](std::optional<int> n) { return n ? std::optional<double>(*n) : std::nullopt; };
    field(QStringLiteral("Stages"))->setOptionalValue(asDouble(v.grid.stages));
    field(QStringLiteral("Lateral nodes"))->setOptionalValue(asDouble(v.grid.lateralNodes));
    field(QStringLiteral("Lateral spacing"))->setOptionalValue(v.grid.lateralSpacing_nm);
    field(QStringLiteral("Max lateral step"))->setValue(v.grid.maxLateralStep);
    const int source = environmentSource_->findData(QString::fromStdString(std::string(v.environment.sourceName())));
    environmentSource_->setCurrentIndex(std::max(0, source));
    // Files as absolute paths (relative ones are relative to the voyage
    // file's folder), so that saving the voyage elsewhere keeps them.
    forecastFiles_->clear();
    const core::ForecastFilesSettings* forecast = v.environment.files();
    QStringList files;
    if (forecast)
        for (const std::string& f : forecast->files)
            files << QDir(QString::fromStdString(v.baseDirectory)).absoluteFilePath(QString::fromStdString(f));
    for (const QString& path : files) {
        auto* item = new QListWidgetItem(QFileInfo(path).fileName(), forecastFiles_);
        item->setData(Qt::UserRole, QDir::cleanPath(path));
        item->setToolTip(QDir::toNativeSeparators(QDir::cleanPath(path)));
    }
    const std::string bnFrom(core::beaufortSourceName(forecast ? forecast->bnFrom : core::BeaufortSource::Auto));
    bnFrom_->setCurrentIndex(std::max(0, bnFrom_->findData(QString::fromStdString(bnFrom))));
    holdForecast_->setChecked(forecast && forecast->outsideForecast == core::OutsideForecast::Hold);
    extrapolate_->setChecked(v.ship.extrapolate);
    const std::optional<core::UtcTime> departure = v.departureTime;
    departureTimeSet_->setChecked(departure.has_value());
    departureTime_->setDateTime(departure ? QDateTime::fromSecsSinceEpoch(departure->wholeSeconds(), Qt::UTC)
                                          : QDateTime(QDate(2026, 1, 1), QTime(0, 0), Qt::UTC));
    // A land file of the voyage's own is offered beside the two built-in choices.
    while (land_->count() > 2)
        land_->removeItem(2);
    if (v.land != "default" && v.land != "none")
        land_->addItem(QString::fromStdString(v.land).section(QLatin1Char('/'), -1), QString::fromStdString(v.land));
    land_->setCurrentIndex(std::max(0, land_->findData(QString::fromStdString(v.land))));
    field(QStringLiteral("Distance off the coast"))->setValue(v.landSafetyDistance_nm);
    field(QStringLiteral("Max Beaufort"))->setOptionalValue(v.limits.maxBeaufort);
    field(QStringLiteral("Max wave height"))->setOptionalValue(v.limits.maxWaveHeight_m);
    const core::PaperFieldSettings paper = v.environment.paper() ? *v.environment.paper() : core::PaperFieldSettings{};
    selectData(angleUnit_, paper.bnAngleUnit);
    field(QStringLiteral("C_form K"))->setValue(v.speedLoss.cformK);
    selectData(weatherDirection_, v.speedLoss.weatherDirection);
    clipGain_->setChecked(v.speedLoss.clipGain);
    field(QStringLiteral("Current speed"))->setValue(paper.currentSpeed_mps);
    field(QStringLiteral("Gyre semi-axis lon"))->setValue(paper.gyreSemiAxisLon_deg);
    field(QStringLiteral("Gyre semi-axis lat"))->setValue(paper.gyreSemiAxisLat_deg);
    field(QStringLiteral("Samples per leg"))->setValue(v.environment.samplesPerLeg);
    selectData(currentModel_, v.currentModel);
    selectData(powerModel_, v.powerModel);
    selectData(search_, v.search);
    updateEnvironmentControls();
    showMessage(QString(), false);
    loading_ = false;
}

void VoyagePanel::checkCrossFields(QStringList& problems)
{
    auto pair = [&](const QString& lo, const QString& hi, const QString& step, const QString& unit) {
        NumberField* a = field(lo);
        NumberField* b = field(hi);
        NumberField* s = field(step);
        const auto va = a->value(), vb = b->value(), vs = s->value();
        if (va && vb && *va > *vb) {
            const QString m = QStringLiteral("%1 (%2 %3) is above %4 (%5 %3)").arg(lo).arg(*va).arg(unit, hi).arg(*vb);
            a->setError(m);
            b->setError(m);
            problems << m;
        } else if (va && vb && vs && *vb > *va && *vs > *vb - *va) {
            const QString m = QStringLiteral("%1 (%2 %3) is larger than the range %4 to %5 %3")
                                  .arg(step).arg(*vs).arg(unit).arg(*va).arg(*vb);
            s->setError(m);
            problems << m;
        }
    };
    pair(QStringLiteral("Speed min"), QStringLiteral("Speed max"), QStringLiteral("Speed step"), QStringLiteral("kn"));
    pair(QStringLiteral("rpm min"), QStringLiteral("rpm max"), QStringLiteral("rpm step"), QStringLiteral("rpm"));
    const auto d = departure_->port();
    const auto a = arrival_->port();
    if (d && a && core::geodesicInverse(d->position, a->position).distance_m < 1852.0) {
        const QString m = QStringLiteral("Departure and arrival are less than 1 nm apart");
        arrival_->latitudeField()->setError(m);
        problems << m;
    }
    bool any = false;
    for (auto& [name, check] : strategies_)
        any = any || check->isChecked();
    if (!any)
        problems << QStringLiteral("No strategy is selected; tick at least one");
}

void VoyagePanel::checkFittedRanges(const core::Voyage& v, QStringList& problems)
{
    // The field each range key of core's check is typed in.
    static const std::map<std::string, QString> fieldOfKey = {
        {"rpm.min", QStringLiteral("rpm min")},         {"rpm.max", QStringLiteral("rpm max")},
        {"speed_kn.min", QStringLiteral("Speed min")}, {"speed_kn.max", QStringLiteral("Speed max")}};
    for (const core::FittedRangeExcess& excess : core::fittedRangeExcesses(v.ship, core::shipDuty(v))) {
        const auto it = fieldOfKey.find(excess.key);
        NumberField* at = it == fieldOfKey.end() ? nullptr : field(it->second);
        const QString label = at ? at->what() : QString::fromStdString(excess.key);
        if (v.ship.extrapolate) {
            cautions_ << QStringLiteral("Extrapolating: %1").arg(QString::fromStdString(excess.note));
            if (at)
                at->setToolTip(QString::fromStdString(excess.note));
            continue;
        }
        const QString m = QStringLiteral("%1: %2; tick “%3” to plan with it anyway")
                              .arg(label, QString::fromStdString(excess.error), extrapolate_->text());
        if (at)
            at->setError(m);
        problems << m;
    }
}

std::optional<core::Voyage> VoyagePanel::voyage(QStringList* problemsOut)
{
    QStringList problems;
    cautions_.clear();
    for (auto& [name, f] : fields_) {
        f->setError(f->problem());
        if (f->hasError())
            problems << f->problem();
    }
    if (problems.isEmpty())
        checkCrossFields(problems);
    if (!problems.isEmpty()) {
        if (problemsOut)
            *problemsOut = problems;
        return std::nullopt;
    }
    auto num = [this](const char* what) { return *field(QString::fromUtf8(what))->value(); };
    core::Voyage v = base_;
    v.departure = *departure_->port();
    v.arrival = *arrival_->port();
    v.via = seaRoute_->via();
    v.seaRoute.closed = seaRoute_->closed();
    v.timeLimit_h = num("Time limit");
    v.strategies.clear();
    for (const auto& info : core::kStrategies)
        if (strategies_.at(std::string(info.name))->isChecked())
            v.strategies.push_back(info.strategy);
    v.speed_kn = {num("Speed min"), num("Speed max"), num("Speed step")};
    v.rpm = {num("rpm min"), num("rpm max"), num("rpm step")};
    v.ship.lpp_m = num("Length Lpp");
    v.ship.beam_m = num("Beam");
    v.ship.draught_m = num("Draught");
    v.ship.blockCoefficient = num("Block coefficient");
    v.ship.displacement_m3 = num("Displacement");
    v.ship.propellerDiameter_m = num("Propeller diameter");
    v.ship.wakeFraction = num("Wake fraction");
    v.ship.extrapolate = extrapolate_->isChecked();
    v.sfoc_g_per_kWh = num("SFOC");
    const auto whole = [](std::optional<double> x) { return x ? std::optional<int>(int(*x)) : std::nullopt; };
    v.grid.stages = whole(field(QStringLiteral("Stages"))->value());
    v.grid.lateralNodes = whole(field(QStringLiteral("Lateral nodes"))->value());
    v.grid.lateralSpacing_nm = field(QStringLiteral("Lateral spacing"))->value();
    v.grid.maxLateralStep = int(num("Max lateral step"));
    const std::string source = environmentSource_->currentData().toString().toStdString();
    if (source == "files") {
        const QStringList files = forecastFiles();
        if (files.isEmpty()) {
            if (problemsOut)
                *problemsOut = QStringList{QStringLiteral(
                    "Forecast files: none listed; add GRIB or NetCDF files (File → Open forecast files…) or choose "
                    "another environment")};
            return std::nullopt;
        }
        core::ForecastFilesSettings forecast = v.environment.files() ? *v.environment.files() : core::ForecastFilesSettings{};
        forecast.files.clear();
        for (const QString& f : files)
            forecast.files.push_back(f.toStdString());
        forecast.bnFrom = core::beaufortSourceFromName(bnFrom_->currentData().toString().toStdString())
                              .value_or(core::BeaufortSource::Auto);
        forecast.outsideForecast = holdForecast_->isChecked() ? core::OutsideForecast::Hold : core::OutsideForecast::Error;
        v.environment.field = forecast;
    } else if (source == "calm") {
        v.environment.field = core::CalmSettings{};
    } else {
        core::PaperFieldSettings paper = v.environment.paper() ? *v.environment.paper() : core::PaperFieldSettings{};
        paper.bnAngleUnit = dataOf<core::AngleUnit>(angleUnit_);
        paper.currentSpeed_mps = num("Current speed");
        paper.gyreSemiAxisLon_deg = num("Gyre semi-axis lon");
        paper.gyreSemiAxisLat_deg = num("Gyre semi-axis lat");
        v.environment.field = paper;
    }
    // The paper's one sea per stage belongs to its field; any other sea is
    // read along the way, as `--set environment.source=` does in the CLI.
    if (source != "paper" && v.environment.sampling == core::SeaReading::Stage)
        v.environment.sampling = core::SeaReading::Distance;
    v.departureTime = departureTimeSet_->isChecked()
        ? std::optional(core::UtcTime::fromEpochSeconds(double(departureTime_->dateTime().toSecsSinceEpoch())))
        : std::nullopt;
    v.land = land_->currentData().toString().toStdString();
    v.landSafetyDistance_nm = num("Distance off the coast");
    v.limits.maxBeaufort = field(QStringLiteral("Max Beaufort"))->value();
    v.limits.maxWaveHeight_m = field(QStringLiteral("Max wave height"))->value();
    v.speedLoss.cformK = num("C_form K");
    v.speedLoss.weatherDirection = dataOf<core::WeatherDirection>(weatherDirection_);
    v.speedLoss.clipGain = clipGain_->isChecked();
    v.environment.samplesPerLeg = int(num("Samples per leg"));
    v.currentModel = dataOf<core::CurrentModel>(currentModel_);
    v.powerModel = dataOf<core::PowerModel>(powerModel_);
    v.search = dataOf<core::SearchKind>(search_);
    checkFittedRanges(v, problems);
    if (!problems.isEmpty()) {
        if (problemsOut)
            *problemsOut = problems;
        return std::nullopt;
    }
    // Core has the last word: the same validation the CLI applies to a file.
    try {
        core::Voyage checked = core::voyageFromJson(core::voyageToJson(v), "voyage panel");
        checked.baseDirectory = v.baseDirectory;   // not part of the file; relative data paths need it
        return checked;
    } catch (const std::exception& e) {
        if (problemsOut)
            *problemsOut = QStringList{QString::fromStdString(e.what())};
        return std::nullopt;
    }
}

QCheckBox* VoyagePanel::strategyCheck(const std::string& name) const
{
    const auto it = strategies_.find(name);
    return it == strategies_.end() ? nullptr : it->second;
}

void VoyagePanel::setBaseRouteIsGreatCircle(bool isGreatCircle)
{
    for (auto& [name, check] : strategies_)
        check->setText(MapStyle::strategyLabel(name, isGreatCircle));
}

void VoyagePanel::setRunning(bool running)
{
    optimise_->setEnabled(!running);
    cancel_->setEnabled(running);
    if (running) {
        progress_->setValue(0);
        progress_->setFormat(QStringLiteral("Starting…"));
    }
}

void VoyagePanel::setProgress(double fraction, const QString& what)
{
    progress_->setValue(int(std::clamp(fraction, 0.0, 1.0) * 1000.0));
    progress_->setFormat(QStringLiteral("%p%  ") + what);
}

void VoyagePanel::showMessage(const QString& message, bool error)
{
    message_->setText(message);
    messageIsError_ = error && !message.isEmpty();
    message_->setStyleSheet(error ? QStringLiteral("color: #b00000;") : QStringLiteral("color: #205020;"));
    message_->setVisible(!message.isEmpty());
}

} // namespace passage::ui
