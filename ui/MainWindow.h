#pragma once

#include "LayerPanel.h"
#include "MapWidget.h"
#include "OptimiseJob.h"
#include "PortList.h"
#include "ResultsPanel.h"
#include "VoyagePanel.h"

#include <QLabel>
#include <QMainWindow>
#include <QMenu>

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
    const std::shared_ptr<const core::Plan>& plan() const { return plan_; }
    /// What the map and the results table show: the plan's results followed
    /// by those of the imported routes (null when there is neither).
    const std::shared_ptr<const core::Plan>& shownPlan() const { return shownPlan_; }
    /// The evaluations of the imported routes, in import order.
    const std::vector<std::shared_ptr<const core::StrategyResult>>& importedResults() const { return imported_; }
    bool resultsStale() const { return stale_; }
    /// The last error shown (message box or status), for tests and the CLI.
    const QString& lastError() const { return lastError_; }

    /// Shows a built-in voyage ("paper", "paper-smooth").
    bool loadPreset(const QString& name);
    /// Shows a voyage read from a file; false and an error naming the file.
    bool openVoyageFile(const QString& path);
    bool saveVoyageFile(const QString& path);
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

private:
    void buildMenus();
    void buildFileMenu(QMenu* menu);
    void onVoyageEdited();
    void updatePreview(const core::Voyage& voyage);
    void onOptimised(const OptimiseOutcome& outcome);
    void onRouteEvaluated(const EvaluationOutcome& outcome);
    /// Composes shownPlan_ from plan_ and imported_ and hands it to the map and tables.
    void showPlan();
    void onCursor(const core::LatLon& position);
    void onMapClicked(const core::LatLon& position);
    void setStale(bool stale);
    void showError(const QString& title, const QString& message);
    void restoreLayout();
    void saveLayout();
    QString askPath(bool save, const QString& title, const QString& filter, const QString& suffix);

    MainWindowOptions options_;
    PortList ports_;
    MapWidget* map_;
    VoyagePanel* voyagePanel_;
    ResultsPanel* results_;
    LayerPanel* layers_;
    OptimiseJob* job_;
    QLabel* cursorLabel_;
    QString voyagePath_;
    std::shared_ptr<const core::Plan> plan_;
    std::shared_ptr<const core::Planner> planner_;
    std::shared_ptr<const core::Plan> shownPlan_;
    std::vector<std::shared_ptr<const core::StrategyResult>> imported_;
    std::optional<core::Voyage> importVoyage_;   ///< the voyage of the last import, for a plan-less view
    core::EnvironmentPtr previewEnvironment_;
    std::shared_ptr<const core::LandMask> landMask_;   ///< for the cursor read-out
    bool stale_ = false;
    int pickTarget_ = 0;   ///< 0 none, 1 departure, 2 arrival
    QString lastError_;
};

} // namespace passage::ui
