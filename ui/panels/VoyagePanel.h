#pragma once

#include "panels/NumberField.h"
#include "panels/PositionEditor.h"
#include "panels/SeaRouteBox.h"
#include "voyage/Voyage.h"

#include <QCheckBox>
#include <QDateTimeEdit>
#include <QListWidget>
#include <QFormLayout>
#include <QComboBox>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QWidget>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace passage::ui {

/// The voyage being planned, as a form: end points, time limit, ship,
/// strategies, speed and rpm ranges, grid and model settings. It edits a
/// core::Voyage; a value that is wrong is marked at its field and the run
/// is refused with a message naming it.
class VoyagePanel : public QWidget {
    Q_OBJECT
public:
    explicit VoyagePanel(const core::PortList& ports, QWidget* parent = nullptr);

    /// Shows a voyage (from a preset or a file); emits nothing.
    void setVoyage(const core::Voyage& voyage);
    /// The voyage as the form says, validated by the field checks and then
    /// by core (voyageFromJson). On failure: nothing, the bad fields are
    /// marked and `problems` lists why.
    std::optional<core::Voyage> voyage(QStringList* problems = nullptr);

    /// The last voyage given to setVoyage (its settings not on the form are kept).
    const core::Voyage& baseVoyage() const { return base_; }

    void setRunning(bool running);
    void setProgress(double fraction, const QString& what);
    void showMessage(const QString& message, bool error);
    /// True when the message shown is an error (red).
    bool messageIsError() const { return messageIsError_; }

    PositionEditor* departureEditor() const { return departure_; }
    PositionEditor* arrivalEditor() const { return arrival_; }
    QPushButton* optimiseButton() const { return optimise_; }
    QPushButton* cancelButton() const { return cancel_; }
    QProgressBar* progressBar() const { return progress_; }
    QLabel* messageLabel() const { return message_; }
    QComboBox* environmentSource() const { return environmentSource_; }
    /// "default" (Natural Earth 1:50m), "none", or the voyage's own land file.
    QComboBox* landSource() const { return land_; }
    QListWidget* forecastList() const { return forecastFiles_; }
    QDateTimeEdit* departureTimeEdit() const { return departureTime_; }
    QCheckBox* departureTimeSet() const { return departureTimeSet_; }
    /// environment.outside_forecast: "hold" when ticked (forecast files only).
    QCheckBox* holdForecast() const { return holdForecast_; }
    /// ship.extrapolate: plan with rpm or speeds outside the ship's fitted ranges.
    QCheckBox* extrapolateShip() const { return extrapolate_; }
    /// The preset `voyage` is, every setting alike (port names aside), or empty.
    static QString presetOf(const core::Voyage& voyage);
    /// Shows in the Preset box the preset the voyage is, or "custom" when
    /// it is none of them; emits nothing.
    void showPresetOf(const core::Voyage& voyage);
    QComboBox* presetBox() const { return preset_; }
    static inline const QString kCustomPreset = QStringLiteral("custom");
    /// With the departure box unticked, shows the departure the run will
    /// take (the forecast's start) in the departure field; emits nothing.
    void showImpliedDeparture(std::optional<core::UtcSeconds> departure_utc);
    /// Marks the departure time field (amber, `why` as its tooltip) as a
    /// number that cannot be right; an empty `why` clears the mark.
    void setDepartureWarning(const QString& why);
    /// Ticks (or clears) "Hold the forecast outside its valid times"; emits nothing.
    void setHoldForecast(bool hold);
    /// What the last voyage() accepted but the user should know: the ship's
    /// curves extrapolated. Empty when nothing is out of the ordinary.
    const QStringList& cautions() const { return cautions_; }

    /// The forecast files on the form, absolute paths in order.
    QStringList forecastFiles() const;
    /// Puts files on the form after those already there (a file already
    /// listed is not added twice) and switches the environment to them.
    /// Emits nothing; the window checks the files before it calls this.
    void addForecastFiles(const QStringList& paths);
    /// What addForecastFiles() changes, to put it back when the files
    /// cannot be used and the voyage before was not valid either.
    struct ForecastState {
        QStringList files;
        int sourceIndex = 0;
        int weatherDirectionIndex = 0;
    };
    ForecastState forecastState() const;
    /// Puts back a forecastState(); emits nothing.
    void setForecastState(const ForecastState& state);
    /// Via-points and closed canals and straits (Voyage::via, seaRoute.closed).
    SeaRouteBox* seaRouteBox() const { return seaRoute_; }
    /// The strategy checkbox of a strategy name ("great-circle-fixed-rpm").
    QCheckBox* strategyCheck(const std::string& name) const;
    /// Names the two baselines after the last plan's base route: "Great
    /// circle, fixed speed" when it is the great circle, else "Base route,
    /// fixed speed" (MapStyle::strategyLabel).
    void setBaseRouteIsGreatCircle(bool isGreatCircle);
    /// The number field for a setting, by its label (e.g. "Time limit"); for tests.
    NumberField* field(const QString& what) const;

signals:
    /// Any value changed by the user.
    void edited();
    void presetRequested(const QString& name);
    void pickRequested(bool departure);
    void optimiseRequested();
    void cancelRequested();
    /// The Add… button under the forecast files: the window asks for files.
    void addForecastRequested();

private:
    QWidget* buildVoyageBox();
    QWidget* buildShipBox();
    QWidget* buildRangesBox();
    QWidget* buildGridBox();
    QWidget* buildModelBox();
    QWidget* buildWeatherBox();
    /// Paper-field settings only apply to the paper's field, file settings to files.
    void updateEnvironmentControls();
    /// Forecast files come with their weather direction ("from the data"),
    /// the analytic fields with head seas: the direction follows the source
    /// where it still has the other one's default.
    void followSourceWithDirection();
    NumberField* addField(QFormLayout* form, const QString& label, const QString& unit, double min, double max,
                          int decimals);
    QComboBox* addCombo(QFormLayout* form, const QString& label, const QStringList& items);
    void checkCrossFields(QStringList& problems);
    /// Marks the speed and rpm fields whose range leaves the ship's fitted
    /// ranges: problems unless extrapolating, else cautions_.
    void checkFittedRanges(const core::Voyage& voyage, QStringList& problems);

    const core::PortList& ports_;
    core::Voyage base_;
    PositionEditor* departure_ = nullptr;
    PositionEditor* arrival_ = nullptr;
    QComboBox* preset_ = nullptr;
    QComboBox* shipPreset_ = nullptr;
    std::map<QString, NumberField*> fields_;
    std::map<std::string, QCheckBox*> strategies_;
    SeaRouteBox* seaRoute_ = nullptr;
    QComboBox* environmentSource_ = nullptr;
    QListWidget* forecastFiles_ = nullptr;
    QPushButton* removeForecast_ = nullptr;
    QComboBox* bnFrom_ = nullptr;
    QComboBox* land_ = nullptr;
    QCheckBox* departureTimeSet_ = nullptr;
    QCheckBox* holdForecast_ = nullptr;
    QCheckBox* extrapolate_ = nullptr;
    QStringList cautions_;
    QDateTimeEdit* departureTime_ = nullptr;
    QComboBox* angleUnit_ = nullptr;
    QComboBox* weatherDirection_ = nullptr;
    QComboBox* currentModel_ = nullptr;
    QComboBox* powerModel_ = nullptr;
    QComboBox* search_ = nullptr;
    QCheckBox* clipGain_ = nullptr;
    QPushButton* optimise_ = nullptr;
    QPushButton* cancel_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QLabel* message_ = nullptr;
    bool loading_ = false;
    bool showingImpliedDeparture_ = false;
    bool messageIsError_ = false;
};

} // namespace passage::ui
