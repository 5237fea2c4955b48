#pragma once

#include "map/MapWidget.h"
#include "panels/LayerPanel.h"
#include "ports/PortList.h"
#include "routefiles/Route.h"
#include "panels/ResultsPanel.h"
#include "panels/TimeBar.h"
#include "panels/VoyagePanel.h"
#include "window/OptimiseJob.h"
#include "window/PlanningState.h"

#include <QLabel>
#include <QMainWindow>
#include <QMenu>

#include <array>
#include <memory>
#include <optional>
#include <vector>

namespace passage::ui {

struct MainWindowOptions {
    /// Restore and save window geometry and dock layout with QSettings;
    /// off for screenshots and tests so they do not depend on the user's.
    bool rememberLayout = true;
    /// Show errors in message boxes; off for the headless screenshot, which
    /// reports them on stderr instead.
    bool messageBoxes = true;

    /// Neither: for the headless screenshot and the tests, which must not
    /// depend on the user's layout nor wait on a modal box.
    static MainWindowOptions headless()
    {
        MainWindowOptions o;
        o.rememberLayout = false;
        o.messageBoxes = false;
        return o;
    }
};

/// The planner's window: the map in the middle, the voyage panel on the
/// left, layers on the right, results below. It composes the panels and
/// moves data between them and the optimisation job; the file menu lives in
/// MainWindowFiles.cpp.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(const MainWindowOptions& options = {}, QWidget* parent = nullptr);
    ~MainWindow() override;

    MapWidget* map() const { return map_; }
    VoyagePanel* voyagePanel() const { return voyagePanel_; }
    ResultsPanel* resultsPanel() const { return results_; }
    LayerPanel* layerPanel() const { return layers_; }
    OptimiseJob* optimiseJob() const { return job_; }
    TimeBar* timeBar() const { return timeBar_; }
    /// What the window knows of the planning besides its widgets.
    const PlanningState& planningState() const { return state_; }
    const std::shared_ptr<const core::Plan>& plan() const { return state_.plan(); }
    /// What the map and the results table show: the plan's results followed
    /// by those of the imported routes (null when there is neither).
    const std::shared_ptr<const core::Plan>& shownPlan() const { return state_.shownPlan(); }
    /// The evaluations of the imported routes, in import order.
    const std::vector<std::shared_ptr<const core::StrategyResult>>& importedResults() const { return state_.imported(); }
    bool resultsStale() const { return state_.stale(); }
    /// The last error shown (message box or status), for tests and the CLI.
    const QString& lastError() const { return lastError_; }
    /// The last status line in full (the bar may show it elided).
    const QString& statusText() const { return statusText_; }

    /// Shows a built-in voyage ("paper", "paper-smooth").
    bool loadPreset(const QString& name);
    /// Shows a voyage read from a file; false and an error naming the file.
    bool openVoyageFile(const QString& path);
    bool saveVoyageFile(const QString& path);
    /// File → Open forecast files…: adds GRIB/NetCDF files to the voyage's
    /// environment after reading them (all together, as the run will).
    /// False, with an error naming the file and nothing changed, when a file
    /// cannot be used. A forecast that does not cover the voyage's corridor
    /// or time window is kept, with a warning saying what is missing; one
    /// whose every time-dependent field is a one-step file is held (the
    /// hold checkbox ticked) and the panel says so.
    bool openForecastFiles(const QStringList& paths);
    /// Files dropped on the window, by kind: forecasts (.grib2, .grb2, .grib,
    /// .grb, .nc, .nc4), a voyage (.json) or routes to import (.rtz, .gpx,
    /// .geojson, .kml, .csv). False with an error naming a file of another kind.
    bool openDroppedFiles(const QStringList& paths);
    bool exportMapPng(const QString& path);
    bool exportMapSvg(const QString& path);
    /// Writes the selected route through core's route files; the format
    /// follows the extension (.rtz, .gpx, .geojson, .kml, .csv).
    bool exportRoute(const QString& path);

    /// Validates the panel and starts the worker; false (with a message) when
    /// the voyage is invalid or a run is going.
    bool startOptimisation();
    void cancelOptimisation();

public slots:
    /// File → Import route…: reads a route file (RTZ, GPX, GeoJSON, CSV,
    /// KML) and evaluates it on the worker with the current voyage as
    /// "imported: <file name>", least fuel along its track within the time
    /// limit. False (with an error naming the file) when the file cannot be
    /// read, the voyage is invalid or an import is being evaluated;
    /// routeImported() reports the end of an evaluation that started.
    bool importRoute(const QString& path);

signals:
    void optimisationStarted();
    /// After every run: ok, cancelled or failed (see optimiseJob()->lastOutcome()).
    void optimisationFinished(bool ok);
    /// After every import: ok, or failed (see lastError()).
    void routeImported(bool ok);

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void buildMenus();
    void buildFileMenu(QMenu* menu);
    void onVoyageEdited();
    /// Shows the voyage's end points, grid and environment before a run.
    /// The environment is read again only when its settings changed. Returns
    /// why the environment could not be made (empty when it could).
    QString updatePreview(const core::Voyage& voyage);
    /// Shows `environment`, made from `voyage`, and remembers what it was made from.
    void setPreviewEnvironment(const core::Voyage& voyage, core::EnvironmentPtr environment);
    /// The preview environment for `voyage`: the one shown, shifted to a new
    /// departure, or made again, as PlanningState::environmentChange() says.
    core::EnvironmentPtr previewEnvironmentFor(const core::Voyage& voyage) const;
    /// Fits the time bar to what is shown: the time limit or the last ETA,
    /// the departure time and whether the weather moves.
    void updateTimeBar();
    /// Warns (panel message and status bar) when the forecast does not
    /// cover the voyage's corridor or time window, naming the hold checkbox
    /// when the window is the trouble; else shows the coverage's notes (a
    /// field held) and the panel's cautions.
    void checkForecastCoverage(const core::Voyage& voyage);
    /// Why the departure cannot be right for the forecast: a departure
    /// time in a year the forecast's valid times do not touch (held, it
    /// would sail another year's weather). Empty when it can.
    static QString forecastYearMismatch(const core::Voyage& voyage, const core::Environment& environment);
    /// The map's grid before a run: the last run's passage when the voyage
    /// is prepared alike (PreparedPassage::preparedAlike), else the grid
    /// already shown when its end points and settings are the same, else a
    /// new one.
    void showPreviewGrid(const core::Voyage& voyage);
    /// The map's base route, canals and closed areas, and the layer's name:
    /// the plan's when it has a base route, else the grid's great circle.
    void showBaseRoute(const core::Plan* plan, const core::RouteGrid& grid);
    /// The sentence that names the hold checkbox as the way out.
    QString holdAdvice() const;
    /// The one valid time when every time-dependent field is a one-step file.
    static std::optional<core::UtcSeconds> oneStepValidTime(const core::Environment& environment);
    void onOptimised(const OptimiseOutcome& outcome);
    /// A run that came back without a plan: nothing of the last one stays
    /// on screen, and the results panel says why, in the panel's words.
    void showFailedRun(const QString& error);
    /// Departure or arrival moved: the plan and the imports of the old
    /// ports no longer apply and are dropped, with a word in the status bar.
    void dropResultsForOtherEnds(const core::Voyage& voyage);
    /// Imports evaluated with another voyage than the run's: those with the
    /// run's ports are evaluated again with it, one after another; the rest dropped.
    void followRunVoyage(const core::Voyage& voyage);
    void evaluateNextReimport();
    /// Reads a route file and starts its evaluation with `voyage`.
    bool evaluateImport(const QString& path, const core::Voyage& voyage);
    void onRouteEvaluated(const EvaluationOutcome& outcome);
    /// Hands the state's shown plan to the map and tables.
    void showPlan();
    void onCursor(const core::LatLon& position);
    void onMapClicked(const core::LatLon& position);
    void setStale(bool stale);
    /// The route of `result` for a bridge format: a planned row reduced only as
    /// far as its evaluation keeps to the plan (core::reduceForBridge).
    core::Route routeForBridge(const core::Route& route, const core::StrategyResult& result) const;
    void showError(const QString& title, const QString& message);
    /// A status line, elided to the bar's width; the whole line is its tooltip.
    void showStatus(const QString& message, int timeout_ms = 0);
    void restoreLayout();
    void saveLayout();
    QString askPath(bool save, const QString& title, const QString& filter, const QString& suffix);
    static QString forecastFileFilter();
    static bool isForecastFile(const QString& path);

    MainWindowOptions options_;
    core::PortList ports_; ///< the shipped list; empty when it cannot be read
    MapWidget* map_;
    VoyagePanel* voyagePanel_;
    ResultsPanel* results_;
    LayerPanel* layers_;
    OptimiseJob* job_;
    QLabel* cursorLabel_;
    PlanningState state_;
    TimeBar* timeBar_;
    std::shared_ptr<const core::LandMask> landMask_;   ///< for the cursor read-out
    /// The grid the preview built, and the end points and grid settings it was built from.
    std::shared_ptr<const core::RouteGrid> previewGrid_;
    std::array<double, 8> previewGridKey_{};
    std::optional<core::LatLon> lastCursor_;   ///< for the read-out when the time moves
    int pickTarget_ = 0;   ///< 0 none, 1 departure, 2 arrival
    std::optional<core::Voyage> runVoyage_;   ///< the voyage of the run going or last started
    std::vector<PlanningState::ImportedRoute> reimports_;   ///< imports waiting to be evaluated again
    QString lastError_;
    QString statusText_;
};

} // namespace passage::ui
