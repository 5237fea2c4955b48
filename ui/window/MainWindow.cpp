#include "window/MainWindow.h"

#include "util/UtcTime.h"
#include "map/MapLegend.h"
#include "map/MapRenderer.h"
#include "map/MapStyle.h"
#include "panels/PanelWords.h"
#include "panels/PositionEditor.h"
#include "plan/DerivedResults.h"
#include "routefiles/RouteFormat.h"
#include "util/Error.h"

#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QMimeData>
#include <QVBoxLayout>
#include <QMenuBar>
#include <QMessageBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QSettings>
#include <QStatusBar>
#include <QDateTime>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace passage::ui {

MainWindow::MainWindow(const MainWindowOptions& options, QWidget* parent)
    : QMainWindow(parent)
    , options_(options)
{
    setWindowTitle(QStringLiteral("Passage — weather routing planner"));
    setWindowIcon(QIcon(QStringLiteral(":/passage/icons/passage.svg")));
    setObjectName(QStringLiteral("passageMainWindow"));
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowNestedDocks);
    QString portError;
    try {
        ports_ = core::PortList::shipped();
    } catch (const core::InputError& e) {
        portError = QString::fromStdString(e.what());
    }

    // The map with the time bar under it.
    auto* centre = new QWidget(this);
    auto* centreLayout = new QVBoxLayout(centre);
    centreLayout->setContentsMargins(0, 0, 0, 0);
    centreLayout->setSpacing(0);
    map_ = new MapWidget(centre);
    map_->setObjectName(QStringLiteral("map"));
    timeBar_ = new TimeBar(centre);
    centreLayout->addWidget(map_, 1);
    centreLayout->addWidget(timeBar_);
    setCentralWidget(centre);
    setAcceptDrops(true);
    job_ = new OptimiseJob(this);

    voyagePanel_ = new VoyagePanel(ports_);
    // Wide enough for a port, its coordinates and the Pick button on one line.
    voyagePanel_->setMinimumWidth(372);
    auto* voyageDock = new QDockWidget(QStringLiteral("Voyage"), this);
    voyageDock->setObjectName(QStringLiteral("voyageDock"));
    voyageDock->setWidget(voyagePanel_);
    voyageDock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetClosable);
    addDockWidget(Qt::LeftDockWidgetArea, voyageDock);

    layers_ = new LayerPanel;
    auto* layerDock = new QDockWidget(QStringLiteral("Layers"), this);
    layerDock->setObjectName(QStringLiteral("layerDock"));
    layerDock->setWidget(layers_);
    layerDock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetClosable);
    addDockWidget(Qt::RightDockWidgetArea, layerDock);

    results_ = new ResultsPanel;
    auto* resultsDock = new QDockWidget(QStringLiteral("Results"), this);
    resultsDock->setObjectName(QStringLiteral("resultsDock"));
    resultsDock->setWidget(results_);
    resultsDock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetClosable);
    addDockWidget(Qt::BottomDockWidgetArea, resultsDock);
    // The voyage panel keeps the full height on the left; the results take
    // the whole width under the map and the (short) layer list.
    setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
    setCorner(Qt::BottomRightCorner, Qt::BottomDockWidgetArea);
    resizeDocks({voyageDock, layerDock}, {380, 175}, Qt::Horizontal);
    resizeDocks({resultsDock}, {330}, Qt::Vertical);

    cursorLabel_ = new QLabel(QStringLiteral("Move the pointer over the map"));
    cursorLabel_->setObjectName(QStringLiteral("cursorLabel"));
    // A long read-out must not widen the window past a laptop's screen.
    cursorLabel_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    statusBar()->addWidget(cursorLabel_, 1);

    buildMenus();
    // Before Help, which comes last.
    auto* docks = new QMenu(QStringLiteral("&Panels"), this);
    menuBar()->insertMenu(menuBar()->actions().last(), docks);
    docks->addAction(voyageDock->toggleViewAction());
    docks->addAction(layerDock->toggleViewAction());
    docks->addAction(resultsDock->toggleViewAction());

    connect(voyagePanel_, &VoyagePanel::edited, this, &MainWindow::onVoyageEdited);
    connect(voyagePanel_, &VoyagePanel::presetRequested, this, [this](const QString& name) {
        loadPreset(name);
        setStale(state_.plan() != nullptr);
    });
    connect(voyagePanel_, &VoyagePanel::optimiseRequested, this, &MainWindow::startOptimisation);
    connect(voyagePanel_, &VoyagePanel::addForecastRequested, this, [this] {
        QSettings settings;
        const QStringList paths = QFileDialog::getOpenFileNames(
            this, QStringLiteral("Open forecast files"), settings.value(QStringLiteral("files/lastDir")).toString(),
            forecastFileFilter());
        if (!paths.isEmpty()) {
            settings.setValue(QStringLiteral("files/lastDir"), QFileInfo(paths.first()).absolutePath());
            openForecastFiles(paths);
        }
    });
    connect(timeBar_, &TimeBar::timeChanged, this, [this](double time_h) {
        state_.setTime_h(time_h);
        map_->setEnvironmentTime(time_h * 3600.0);
        results_->setTime_h(time_h);
        if (lastCursor_)
            onCursor(*lastCursor_);
    });
    connect(voyagePanel_, &VoyagePanel::cancelRequested, this, &MainWindow::cancelOptimisation);
    connect(voyagePanel_, &VoyagePanel::pickRequested, this, [this](bool departure) {
        pickTarget_ = departure ? 1 : 2;
        map_->setCursor(Qt::CrossCursor);
        showStatus(
            QStringLiteral("Click on the map to set the %1").arg(departure ? QStringLiteral("departure") : QStringLiteral("arrival")));
    });
    connect(layers_, &LayerPanel::layersChanged, map_, &MapWidget::setLayers);
    connect(layers_, &LayerPanel::projectionChanged, map_, &MapWidget::setProjection);
    connect(layers_, &LayerPanel::resetViewRequested, map_, &MapWidget::resetView);
    connect(map_, &MapWidget::cursorMoved, this, &MainWindow::onCursor);
    connect(map_, &MapWidget::cursorLeft, this, [this] {
        lastCursor_.reset();
        cursorLabel_->setText(QString());
    });
    connect(map_, &MapWidget::clicked, this, &MainWindow::onMapClicked);
    connect(results_, &ResultsPanel::legActivated, this, [this](double start_h) {
        // The first step of the bar on the leg, not the nearest (which may fall on the leg before).
        timeBar_->setTime_h(std::ceil(start_h * TimeBar::kStepsPerHour - 1e-9) / TimeBar::kStepsPerHour);
    });
    connect(results_, &ResultsPanel::strategySelected, this,
            [this](const std::string& s) {
                state_.setSelectedStrategy(s);
                map_->setSelectedStrategy(s);
            });
    connect(job_, &OptimiseJob::progress, voyagePanel_, &VoyagePanel::setProgress);
    connect(job_, &OptimiseJob::finished, this, &MainWindow::onOptimised);
    connect(job_, &OptimiseJob::evaluationFinished, this, &MainWindow::onRouteEvaluated);
    connect(job_, &OptimiseJob::workerStopped, this, [this](double latency_s) {
        if (!job_->isRunning())
            showStatus(
                QStringLiteral("Cancelled; the solver stopped %1 ms after Cancel").arg(latency_s * 1000.0, 0, 'f', 0),
                10000);
    });

    QString landError;
    map_->setLand(LandGeometry::loadDefault(&landError, &landMask_));
    if (!landError.isEmpty())
        showStatus(QStringLiteral("No land drawn: %1").arg(landError), 10000);
    if (!portError.isEmpty())
        showStatus(portError, 10000);

    loadPreset(QStringLiteral("paper"));
    resize(1600, 1000);
    if (options_.rememberLayout)
        restoreLayout();
}

MainWindow::~MainWindow() = default;

void MainWindow::buildMenus()
{
    buildFileMenu(menuBar()->addMenu(QStringLiteral("&File")));

    QMenu* voyage = menuBar()->addMenu(QStringLiteral("&Voyage"));
    QAction* run = voyage->addAction(QStringLiteral("&Optimise"), this, &MainWindow::startOptimisation);
    run->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
    QAction* stop = voyage->addAction(QStringLiteral("&Cancel optimisation"), this, &MainWindow::cancelOptimisation);
    stop->setShortcut(QKeySequence(Qt::Key_Escape));
    voyage->addSeparator();
    for (const std::string& name : core::voyagePresetNames()) {
        const QString preset = QString::fromStdString(name);
        voyage->addAction(QStringLiteral("Load preset “%1”").arg(preset), this, [this, preset] {
            loadPreset(preset);
            setStale(state_.plan() != nullptr);
        });
    }

    QMenu* view = menuBar()->addMenu(QStringLiteral("&View"));
    auto* projections = new QActionGroup(this);
    for (ProjectionKind kind : {ProjectionKind::Mercator, ProjectionKind::Equirectangular}) {
        QAction* a = view->addAction(projectionName(kind));
        a->setCheckable(true);
        a->setChecked(kind == ProjectionKind::Mercator);
        a->setShortcut(kind == ProjectionKind::Mercator ? QKeySequence(Qt::CTRL | Qt::Key_M)
                                                        : QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_M));
        projections->addAction(a);
        connect(a, &QAction::triggered, this, [this, kind] {
            layers_->setProjection(kind);
            map_->setProjection(kind);
        });
    }
    view->addSeparator();
    view->addAction(QStringLiteral("&Whole voyage"), QKeySequence(Qt::CTRL | Qt::Key_0), map_, &MapWidget::resetView);
    view->addAction(QStringLiteral("Zoom &in"), QKeySequence::ZoomIn, this, [this] { map_->zoomBy(1.25); });
    view->addAction(QStringLiteral("Zoom &out"), QKeySequence::ZoomOut, this, [this] { map_->zoomBy(0.8); });
    QAction* grid = view->addAction(QStringLiteral("&Grid nodes"));
    grid->setCheckable(true);
    grid->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_G));
    connect(grid, &QAction::toggled, this, [this](bool on) {
        MapLayers l = layers_->layers();
        l.gridNodes = on;
        layers_->setLayers(l);
        map_->setLayers(l);
    });

    QMenu* help = menuBar()->addMenu(QStringLiteral("&Help"));
    help->addAction(QStringLiteral("&About Passage"), this, [this] {
        QMessageBox::about(this, QStringLiteral("About Passage"),
                           QStringLiteral("<b>Passage</b> %1<br>Weather routing for ships after Park &amp; Kim: "
                                          "fixed speed, fixed rpm and variable rpm over a grid around the great "
                                          "circle.<br>Land: Natural Earth (public domain). Font: DejaVu Sans.")
                               .arg(QStringLiteral(PASSAGE_VERSION)));
    });
}

bool MainWindow::loadPreset(const QString& name)
{
    try {
        const core::Voyage v = core::voyageFromJson(core::voyagePresetJson(name.toStdString()), name.toStdString());
        voyagePanel_->setVoyage(v);
        state_.setVoyagePath({});
        updatePreview(v);
        map_->resetView();
        return true;
    } catch (const std::exception& e) {
        showError(QStringLiteral("Preset"), QStringLiteral("Preset “%1”: %2").arg(name, QString::fromStdString(e.what())));
        return false;
    }
}

void MainWindow::setPreviewEnvironment(const core::Voyage& v, core::EnvironmentPtr environment)
{
    state_.setPreviewEnvironment(v, std::move(environment));
    map_->setEnvironment(state_.previewEnvironment());
}

core::EnvironmentPtr MainWindow::previewEnvironmentFor(const core::Voyage& v) const
{
    const PlanningState::EnvironmentChange change = state_.environmentChange(v);
    if (change == PlanningState::EnvironmentChange::None)
        return state_.previewEnvironment();
    if (change == PlanningState::EnvironmentChange::DepartureOnly && state_.previewEnvironment() && v.departureTime)
        return state_.previewEnvironment()->atDeparture(v.departureTime->wholeSeconds());
    return core::makeEnvironment(v);
}

QString MainWindow::updatePreview(const core::Voyage& v)
{
    const MapScene& shown = map_->scene();
    const auto same = [](const core::LatLon& a, const core::LatLon& b) {
        return a.lat_deg == b.lat_deg && a.lon_deg == b.lon_deg;
    };
    const bool portsMoved = !same(shown.departure.position, v.departure.position)
                            || !same(shown.arrival.position, v.arrival.position);
    dropResultsForOtherEnds(v);
    voyagePanel_->showPresetOf(v);
    map_->setEndpoints(v.departure, v.arrival);
    map_->setDepartureTime(v.departureTimeText());
    map_->setLimits(v.limits, v.environment.samplesPerLeg);
    state_.setPreviewTimeLimit_h(v.timeLimit_h);
    QString environmentError;
    // Forecast files are read again only when the environment's settings
    // change, not on every keystroke elsewhere in the form; a new departure
    // time over the same files reuses the fields already read.
    if (state_.environmentChange(v) != PlanningState::EnvironmentChange::None) {
        try {
            setPreviewEnvironment(v, previewEnvironmentFor(v));
        } catch (const std::exception& e) {
            environmentError = QString::fromStdString(e.what());
            // Never show a field the voyage no longer asks for.
            state_.clearPreviewEnvironment();
            map_->setEnvironment(nullptr);
            showStatus(QStringLiteral("Environment: %1").arg(environmentError), 10000);
        }
    }
    if (!v.departureTime) {
        const core::EnvironmentPtr& env = state_.previewEnvironment();
        voyagePanel_->showImpliedDeparture(env ? env->departureTime_utc() : std::nullopt);
    }
    showPreviewGrid(v);
    // New ports: show the whole of the new voyage.
    if (portsMoved)
        map_->resetView();
    if (environmentError.isEmpty())
        checkForecastCoverage(v);
    updateTimeBar();
    return environmentError;
}

void MainWindow::showPreviewGrid(const core::Voyage& v)
{
    // After a run, a voyage that differs from it only in departure, time
    // limit or strategies sails the run's passage: its grid (nodes on land
    // marked) and the plan's land-checked legs stay on the map, and nothing
    // is rebuilt on the GUI thread.
    const std::shared_ptr<const core::Planner>& planner = state_.planner();
    if (planner && planner->passage()->preparedAlike(v)) {
        const std::shared_ptr<const core::RouteGrid>& grid = planner->passage()->grid();
        showBaseRoute(state_.plan().get(), *grid);
        if (map_->scene().grid != grid)
            map_->setGrid(grid);
        return;
    }
    // A keystroke elsewhere in the form keeps the grid shown, and with it
    // the map's graph of legs for the limits.
    const std::array<double, 8> key = {v.departure.position.lat_deg, v.departure.position.lon_deg,
                                       v.arrival.position.lat_deg,   v.arrival.position.lon_deg,
                                       double(v.grid.stages.value_or(0)),
                                       double(v.grid.lateralNodes.value_or(-1)),
                                       v.grid.lateralSpacing_nm.value_or(0.0),
                                       double(v.grid.maxLateralStep)};
    if (previewGrid_ && map_->scene().grid == previewGrid_ && key == previewGridKey_)
        return;
    try {
        previewGrid_ = std::make_shared<const core::RouteGrid>(v.departure.position, v.arrival.position, v.grid);
        previewGridKey_ = key;
        showBaseRoute(nullptr, *previewGrid_);
        map_->setGrid(previewGrid_);
    } catch (const std::exception& e) {
        previewGrid_.reset();
        showStatus(QStringLiteral("Grid: %1").arg(QString::fromStdString(e.what())), 8000);
    }
}

void MainWindow::showBaseRoute(const core::Plan* plan, const core::RouteGrid& grid)
{
    const bool planned = plan && plan->baseRoute.size() >= 2;
    const bool isGreatCircle = !planned || plan->baseRouteIsGreatCircle;
    map_->setBaseRoute(planned ? plan->baseRoute : grid.centreLine(), isGreatCircle);
    map_->setSeaRouteFeatures(planned ? plan->canals : std::vector<core::PlanCanal>(),
                              planned ? plan->closedAreas : std::vector<core::PlanArea>());
    layers_->setBaseRouteIsGreatCircle(isGreatCircle);
    voyagePanel_->setBaseRouteIsGreatCircle(isGreatCircle);
}

void MainWindow::checkForecastCoverage(const core::Voyage& v)
{
    voyagePanel_->setDepartureWarning(QString());
    const auto& grid = map_->scene().grid;
    const core::EnvironmentPtr& env = state_.previewEnvironment();
    if (!env || !grid)
        return;
    QStringList notices = voyagePanel_->cautions();
    // The planner's own check, on the corridor it will use (sea nodes only).
    const core::Coverage coverage =
        env->coverage(core::seaCorridor(*grid, landMask_.get()), 0.0, v.timeLimit_h * 3600.0);
    if (!coverage.ok) {
        const QString why = QString::fromStdString(coverage.reason);
        voyagePanel_->showMessage(QStringLiteral("The forecast does not cover this voyage: %1%2")
                                      .arg(why, coverage.outsideValidTimes ? holdAdvice() : QString()),
                                  true);
        showStatus(QStringLiteral("Forecast: %1").arg(why), 10000);
        return;
    }
    for (const std::string& note : coverage.notes)
        notices << QString::fromStdString(note);
    const QString otherYear = forecastYearMismatch(v, *env);
    voyagePanel_->setDepartureWarning(otherYear);
    if (!otherYear.isEmpty())
        notices.prepend(otherYear);
    if (!notices.isEmpty())
        voyagePanel_->showMessage(notices.join(QLatin1Char('\n')), !otherYear.isEmpty());
}

QString MainWindow::forecastYearMismatch(const core::Voyage& v, const core::Environment& env)
{
    const std::optional<core::ValidTimes> valid = env.validTimes();
    if (!v.departureTime || !valid)
        return {};
    const auto year = [](core::UtcSeconds t) { return QDateTime::fromSecsSinceEpoch(t, Qt::UTC).date().year(); };
    const int departure = year(v.departureTime->wholeSeconds());
    if (departure >= year(valid->first_utc) && departure <= year(valid->last_utc))
        return {};
    const auto text = [](core::UtcSeconds t) {
        return QDateTime::fromSecsSinceEpoch(t, Qt::UTC).toString(QStringLiteral("yyyy-MM-dd HH:mm"));
    };
    return QStringLiteral("Departure %1 UTC is in another year than the forecast (valid %2 to %3 UTC): the weather "
                          "of %4 would be sailed in %5. Check Departure in the Weather and limits box")
        .arg(text(v.departureTime->wholeSeconds()), text(valid->first_utc), text(valid->last_utc))
        .arg(year(valid->first_utc))
        .arg(departure);
}

QString MainWindow::holdAdvice() const
{
    return QStringLiteral(". To sail it anyway on the forecast's nearest step, tick “%1” (Weather and limits)")
        .arg(voyagePanel_->holdForecast()->text());
}

std::optional<core::UtcSeconds> MainWindow::oneStepValidTime(const core::Environment& env)
{
    const std::optional<core::ValidTimes> valid = env.validTimes();
    if (!valid || !valid->singleTime())
        return std::nullopt;
    for (const core::EnvironmentField& f : env.fields())
        if (f.validTimes && !f.validTimes->singleTime())
            return std::nullopt;
    return valid->first_utc;
}

void MainWindow::updateTimeBar()
{
    const core::EnvironmentPtr& env = map_->scene().environment;
    timeBar_->setSpan_h(state_.timeSpan_h());
    timeBar_->setDeparture(MapLegend::departureUtc(map_->scene()));
    timeBar_->setTimeDependent(env && env->timeDependent());
    map_->setEnvironmentTime(timeBar_->time_h() * 3600.0);
}

QString MainWindow::forecastFileFilter()
{
    return QStringLiteral("Forecasts (*.grib2 *.grb2 *.grib *.grb *.grib1 *.grb1 *.nc *.nc4);;All files (*)");
}

bool MainWindow::isForecastFile(const QString& path)
{
    static const QStringList suffixes = {QStringLiteral("grib2"), QStringLiteral("grb2"), QStringLiteral("grib"),
                                         QStringLiteral("grb"),   QStringLiteral("grib1"), QStringLiteral("grb1"),
                                         QStringLiteral("nc"),    QStringLiteral("nc4")};
    return suffixes.contains(QFileInfo(path).suffix().toLower());
}

bool MainWindow::openForecastFiles(const QStringList& paths)
{
    const QString title = QStringLiteral("Open forecast files");
    if (paths.isEmpty())
        return false;
    for (const QString& path : paths)
        if (!QFileInfo(path).isFile()) {
            showError(title, QStringLiteral("%1: no such file; expected a GRIB or NetCDF forecast").arg(path));
            return false;
        }
    // The panel composes the voyage with the files, as it will for the run;
    // they are read (all together) before anything else changes, and the
    // panel goes back to what it was when they cannot be used. The voyage
    // before may lack only the files being added (an emptied Files list).
    QStringList problems;
    const auto v = voyagePanel_->voyage(&problems);
    const VoyagePanel::ForecastState before = voyagePanel_->forecastState();
    voyagePanel_->addForecastFiles(paths);
    std::optional<core::Voyage> now = voyagePanel_->voyage(&problems);
    if (!now && !v) {
        // The forecast is read with the voyage's other settings (departure
        // time, BN source): they must be valid first.
        voyagePanel_->setForecastState(before);
        showError(title, QStringLiteral("%1: not opened, the voyage is not valid:\n• %2")
                             .arg(paths.join(QStringLiteral(", ")), problems.join(QStringLiteral("\n• "))));
        return false;
    }
    core::EnvironmentPtr env;
    QString oneStep;
    try {
        if (!now)
            throw core::InputError(problems.join(QStringLiteral("; ")).toStdString());
        env = core::makeEnvironment(*now);
        // A one-step forecast (the README's GFS file) holds at one time
        // only: no voyage fits in it unless it is held, so it is held for
        // the user, who is told.
        if (const std::optional<core::UtcSeconds> valid = oneStepValidTime(*env)) {
            oneStep = QStringLiteral("One-step forecast (valid %1 UTC only): held for the whole voyage")
                          .arg(QDateTime::fromSecsSinceEpoch(*valid, Qt::UTC).toString(QStringLiteral("yyyy-MM-dd HH:mm")));
            if (!voyagePanel_->holdForecast()->isChecked()) {
                voyagePanel_->setHoldForecast(true);
                now = voyagePanel_->voyage(&problems);
                if (!now)
                    throw core::InputError(problems.join(QStringLiteral("; ")).toStdString());
                env = core::makeEnvironment(*now);
            }
        }
    } catch (const std::exception& e) {
        if (v)
            voyagePanel_->setVoyage(*v);
        else
            voyagePanel_->setForecastState(before);
        const QString why = QString::fromStdString(e.what());
        bool named = false;
        for (const QString& path : paths)
            named = named || why.contains(QFileInfo(path).fileName());
        showError(title, named ? why : QStringLiteral("%1: %2").arg(paths.join(QStringLiteral(", ")), why));
        return false;
    }
    setPreviewEnvironment(*now, env);   // the preview takes what was just read
    voyagePanel_->showMessage(QString(), false);
    updatePreview(*now);
    if (!oneStep.isEmpty()) {
        const QString shown = voyagePanel_->messageLabel()->text();
        voyagePanel_->showMessage(shown.isEmpty() ? oneStep : oneStep + QLatin1Char('\n') + shown,
                                  voyagePanel_->messageIsError());
    }
    setStale(state_.plan() != nullptr);
    showStatus(QStringLiteral("Forecast: %1").arg(QString::fromStdString(env->describe())), 10000);
    return true;
}

bool MainWindow::openDroppedFiles(const QStringList& paths)
{
    QStringList forecasts;
    for (const QString& path : paths) {
        if (isForecastFile(path) || core::routeFormatForPath(path.toStdString()))
            continue;
        showError(QStringLiteral("Open dropped files"),
                  QStringLiteral("%1: not a file Passage opens; expected a forecast (.grib2, .grb2, .grib, .grb, "
                                 ".nc, .nc4), a voyage (.json) or a route (.rtz, .gpx, .geojson, .kml, .csv)")
                      .arg(path));
        return false;
    }
    bool ok = true;
    for (const QString& path : paths) {
        const QString suffix = QFileInfo(path).suffix().toLower();
        if (isForecastFile(path))
            forecasts << path;
        else if (suffix == QLatin1String("json"))
            ok = openVoyageFile(path) && ok;
        else
            ok = importRoute(path) && ok;
    }
    if (!forecasts.isEmpty())
        ok = openForecastFiles(forecasts) && ok;
    return ok;
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
    const QMimeData* mime = event->mimeData();
    bool local = mime->hasUrls();
    for (const QUrl& url : mime->urls())
        local = local && url.isLocalFile();
    if (local)
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event)
{
    QStringList paths;
    for (const QUrl& url : event->mimeData()->urls())
        if (url.isLocalFile())
            paths << url.toLocalFile();
    if (paths.isEmpty())
        return;
    event->acceptProposedAction();
    openDroppedFiles(paths);
}

void MainWindow::onVoyageEdited()
{
    if (state_.plan())
        setStale(true);
    QStringList problems;
    const auto v = voyagePanel_->voyage(&problems);
    if (!v) {
        voyagePanel_->showMessage(problems.join(QLatin1Char('\n')), true);
        return;
    }
    voyagePanel_->showMessage(voyagePanel_->cautions().join(QLatin1Char('\n')), false);
    updatePreview(*v);
}

void MainWindow::setStale(bool stale)
{
    state_.setStale(stale);
    map_->setStale(state_.stale());
    results_->setStale(state_.stale());
}

bool MainWindow::startOptimisation()
{
    if (job_->isRunning()) {
        showStatus(QStringLiteral("An optimisation is already running"), 4000);
        return false;
    }
    QStringList problems;
    const auto v = voyagePanel_->voyage(&problems);
    if (!v) {
        voyagePanel_->showMessage(problems.join(QLatin1Char('\n')), true);
        showError(QStringLiteral("Cannot optimise"),
                  QStringLiteral("The voyage is not valid:\n• %1").arg(problems.join(QStringLiteral("\n• "))));
        return false;
    }
    voyagePanel_->showMessage(QString(), false);
    voyagePanel_->setRunning(true);
    runVoyage_ = *v;
    showStatus(QStringLiteral("Optimising %1 → %2…")
                                 .arg(QString::fromStdString(v->departure.name), QString::fromStdString(v->arrival.name)));
    job_->start(*v);
    emit optimisationStarted();
    return true;
}

void MainWindow::cancelOptimisation()
{
    if (job_->isRunning()) {
        job_->cancel();
        showStatus(QStringLiteral("Cancelling…"));
    }
}

void MainWindow::onOptimised(const OptimiseOutcome& out)
{
    voyagePanel_->setRunning(false);
    if (out.cancelled) {
        voyagePanel_->setProgress(0.0, QStringLiteral("cancelled"));
        showStatus(QStringLiteral("Cancelled"), 10000);
        emit optimisationFinished(false);
        return;
    }
    if (!out.ok()) {
        voyagePanel_->setProgress(0.0, QStringLiteral("failed"));
        showFailedRun(out.error);
        showError(QStringLiteral("Optimisation failed"), out.error);
        emit optimisationFinished(false);
        return;
    }
    state_.setPlan(out.plan, out.planner, runVoyage_);
    results_->showFailure(QString());
    const core::Plan& plan = *state_.plan();
    const std::shared_ptr<const core::Planner>& planner = state_.planner();
    // The map shows what the run used: its environment and its grid (with
    // nodes on land marked), through an aliasing pointer that keeps the
    // planner alive.
    map_->setEnvironment(planner->environment());
    map_->setGrid(std::shared_ptr<const core::RouteGrid>(planner, &planner->grid()));
    showBaseRoute(&plan, planner->grid());
    map_->setDepartureTime(plan.voyage.departureTimeText());
    map_->setLimits(plan.voyage.limits, plan.voyage.environment.samplesPerLeg);
    showPlan();
    // A voyage edited while the run went is not the one its results are for.
    const auto now = voyagePanel_->voyage();
    setStale(!now || !runVoyage_ || !PlanningState::sameVoyage(*now, *runVoyage_));
    // The whole of what came back: its base route, routes and corridor.
    map_->resetView();
    voyagePanel_->setProgress(1.0, QStringLiteral("done in %1 s").arg(out.elapsed_s, 0, 'f', 2));
    showStatus(QStringLiteral("Optimised %1 strategies in %2 s")
                                 .arg(plan.results.size())
                                 .arg(out.elapsed_s, 0, 'f', 2),
                             10000);
    if (runVoyage_)
        followRunVoyage(*runVoyage_);
    emit optimisationFinished(true);
}

void MainWindow::showFailedRun(const QString& error)
{
    state_.clearPlan();
    showPlan();
    setStale(false);
    results_->showFailure(inPanelWords(error.toStdString()));
}

void MainWindow::dropResultsForOtherEnds(const core::Voyage& v)
{
    const core::Voyage* planned = state_.planVoyage() ? &*state_.planVoyage() : (state_.plan() ? &state_.plan()->voyage : nullptr);
    const bool planGoes = planned && !PlanningState::sameEnds(*planned, v);
    std::erase_if(reimports_, [&](const PlanningState::ImportedRoute& r) { return r.voyage && !PlanningState::sameEnds(*r.voyage, v); });
    const auto dropped = state_.takeImportsNotFor(v, true);
    if (planGoes)
        state_.clearPlan();
    if (!planGoes && dropped.empty())
        return;
    results_->showFailure(QString());
    showPlan();
    setStale(false);
    showStatus(QStringLiteral("New departure or arrival: the results of the old ones were cleared%1")
                                 .arg(dropped.empty() ? QString()
                                                      : QStringLiteral(", with %1 imported route(s); import them again "
                                                                       "to evaluate them for this voyage")
                                                            .arg(dropped.size())),
                             10000);
}

void MainWindow::followRunVoyage(const core::Voyage& v)
{
    int dropped = 0;
    for (PlanningState::ImportedRoute& r : state_.takeImportsNotFor(v, false)) {
        if (r.voyage && PlanningState::sameEnds(*r.voyage, v) && !r.path.empty())
            reimports_.push_back(std::move(r));
        else
            ++dropped;
    }
    showPlan();
    if (dropped > 0)
        showStatus(
            QStringLiteral("%1 imported route(s) of another voyage dropped; import them again").arg(dropped), 10000);
    evaluateNextReimport();
}

void MainWindow::evaluateNextReimport()
{
    if (reimports_.empty() || job_->isEvaluating() || !runVoyage_)
        return;
    const PlanningState::ImportedRoute next = reimports_.front();
    reimports_.erase(reimports_.begin());
    if (!evaluateImport(QString::fromStdString(next.path), *runVoyage_))
        evaluateNextReimport();
}

void MainWindow::showPlan()
{
    map_->setPlan(state_.shownPlan());
    results_->setPlan(state_.shownPlan(), state_.relativeFuelBaseline());
    state_.setSelectedStrategy(results_->selectedStrategy());
    map_->setSelectedStrategy(state_.selectedStrategy());
    updateTimeBar();
}

void MainWindow::onCursor(const core::LatLon& p)
{
    lastCursor_ = p;
    QString text = formatPosition(p, 2);
    const core::EnvironmentPtr& env = map_->scene().environment;
    if (landMask_ && landMask_->isLand(p)) {
        text += QStringLiteral("    land");
    } else if (env) {
        const core::Conditions c = env->at(p, map_->scene().environmentTime_s);
        if (std::isfinite(c.beaufort))
            text += QStringLiteral("    BN %1").arg(c.beaufort, 0, 'f', std::floor(c.beaufort) == c.beaufort ? 0 : 1);
        if (std::isfinite(c.weatherFrom_deg))
            text += QStringLiteral(" from %1°").arg(c.weatherFrom_deg, 3, 'f', 0, QLatin1Char('0'));
        if (std::isfinite(c.waveHeight_m))
            text += QStringLiteral("    Hs %1 m").arg(c.waveHeight_m, 0, 'f', 1);
        if (std::isfinite(c.wavePeriod_s))
            text += QStringLiteral(", period %1 s").arg(c.wavePeriod_s, 0, 'f', 1);
        const double speed = std::hypot(c.currentEast_mps, c.currentNorth_mps);
        if (std::isfinite(speed)) {
            const double towards = core::normaliseBearing(std::atan2(c.currentEast_mps, c.currentNorth_mps) * core::kRadToDeg);
            text += speed < 1e-3 ? QStringLiteral("    current 0.00 m/s")
                                 : QStringLiteral("    current %1 m/s (%2 kn) towards %3°")
                                       .arg(speed, 0, 'f', 2)
                                       .arg(speed / core::kMpsPerKnot, 0, 'f', 2)
                                       .arg(towards, 3, 'f', 0, QLatin1Char('0'));
        }
    }
    // A canal near the pointer, or the closed area under it, and why.
    const QString feature = MapRenderer::seaRouteFeatureAt(map_->scene(), map_->scene().viewport.toScreen(p));
    if (!feature.isEmpty())
        text += QStringLiteral("    ") + inPanelWords(feature.toStdString(), map_->scene().baseRouteIsGreatCircle);
    cursorLabel_->setText(text);
}

void MainWindow::onMapClicked(const core::LatLon& p)
{
    if (pickTarget_ == 0)
        return;
    PositionEditor* editor = pickTarget_ == 1 ? voyagePanel_->departureEditor() : voyagePanel_->arrivalEditor();
    pickTarget_ = 0;
    map_->setCursor(Qt::OpenHandCursor);
    editor->setPicked(p);
    showStatus(QStringLiteral("Set to %1").arg(formatPosition(p)), 4000);
}

void MainWindow::showStatus(const QString& message, int timeout_ms)
{
    // The status bar clips a long line at the window's edge: elide it in
    // the middle (its start says what, its end what to do) and keep the
    // whole line as the bar's tooltip.
    statusText_ = message;
    const int room = std::max(80, statusBar()->width() - 24);
    const QString shown = statusBar()->fontMetrics().elidedText(message, Qt::ElideMiddle, room);
    statusBar()->setToolTip(shown == message ? QString() : message);
    statusBar()->showMessage(shown, timeout_ms);
}

void MainWindow::showError(const QString& title, const QString& message)
{
    lastError_ = message;
    showStatus(message.section(QLatin1Char('\n'), 0, 0), 10000);
    if (!options_.messageBoxes)
        return;
    // Window-modal and non-blocking, so a running job and the tests go on.
    auto* box = new QMessageBox(QMessageBox::Warning, title, message, QMessageBox::Ok, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setObjectName(QStringLiteral("errorBox"));
    box->open();
}

void MainWindow::restoreLayout()
{
    QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
    // Layers as a string of 0/1 in MapLayers order; a missing or short
    // value leaves the defaults.
    const QString bits = settings.value(QStringLiteral("map/layers")).toString();
    MapLayers l = layers_->layers();
    bool* flags[] = {&l.beaufort, &l.currents, &l.land, &l.graticule, &l.gridNodes,   &l.baseRoute,
                     &l.routes,   &l.markers,  &l.legend, &l.shipPositions, &l.closedLegs, &l.canalsAndClosedAreas};
    // Settings saved before the canals layer have one flag less: it keeps its default.
    if (bits.size() == int(std::size(flags)) || bits.size() == int(std::size(flags)) - 1) {
        for (int i = 0; i < bits.size(); ++i)
            *flags[i] = bits[i] == QLatin1Char('1');
        layers_->setLayers(l);
        map_->setLayers(l);
    }
    if (settings.value(QStringLiteral("map/projection")).toString() == projectionName(ProjectionKind::Equirectangular)) {
        layers_->setProjection(ProjectionKind::Equirectangular);
        map_->setProjection(ProjectionKind::Equirectangular);
    }
}

void MainWindow::saveLayout()
{
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState());
    const MapLayers l = layers_->layers();
    QString bits;
    for (bool b : {l.beaufort, l.currents, l.land, l.graticule, l.gridNodes, l.baseRoute, l.routes, l.markers, l.legend,
                   l.shipPositions, l.closedLegs, l.canalsAndClosedAreas})
        bits += b ? QLatin1Char('1') : QLatin1Char('0');
    settings.setValue(QStringLiteral("map/layers"), bits);
    settings.setValue(QStringLiteral("map/projection"), projectionName(map_->scene().viewport.projectionKind()));
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (job_->isRunning()) {
        job_->cancel();
        job_->waitForFinished();
    }
    if (options_.rememberLayout)
        saveLayout();
    event->accept();
}

} // namespace passage::ui
