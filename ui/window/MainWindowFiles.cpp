// The File menu of MainWindow: voyages in and out, route and map export.

#include "window/MainWindow.h"

#include "map/MapRenderer.h"
#include "routefiles/RouteFormat.h"
#include "routefiles/RouteReader.h"
#include "routefiles/RouteWriter.h"
#include "routefiles/WaypointReduction.h"
#include "util/AtomicFile.h"

#include <QBuffer>
#include <QFileDialog>
#include <QFileInfo>
#include <QImageWriter>
#include <QSaveFile>
#include <QSettings>
#include <QStatusBar>
#include <QSvgGenerator>

namespace passage::ui {

void MainWindow::buildFileMenu(QMenu* file)
{
    file->addAction(QStringLiteral("&Open voyage…"), QKeySequence::Open, this, [this] {
        const QString path = askPath(false, QStringLiteral("Open voyage"), QStringLiteral("Voyage (*.json)"), QString());
        if (!path.isEmpty())
            openVoyageFile(path);
    });
    file->addAction(QStringLiteral("&Save voyage"), QKeySequence::Save, this, [this] {
        const QString path = state_.voyagePath().empty()
            ? askPath(true, QStringLiteral("Save voyage"), QStringLiteral("Voyage (*.json)"), QStringLiteral("json"))
            : QString::fromStdString(state_.voyagePath());
        if (!path.isEmpty())
            saveVoyageFile(path);
    });
    file->addAction(QStringLiteral("Save voyage &as…"), QKeySequence::SaveAs, this, [this] {
        const QString path =
            askPath(true, QStringLiteral("Save voyage as"), QStringLiteral("Voyage (*.json)"), QStringLiteral("json"));
        if (!path.isEmpty())
            saveVoyageFile(path);
    });
    file->addAction(QStringLiteral("Open &forecast files…"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O), this, [this] {
        emit voyagePanel_->addForecastRequested();
    });
    file->addSeparator();
    file->addAction(QStringLiteral("&Import route…"), QKeySequence(Qt::CTRL | Qt::Key_I), this, [this] {
        const QString path = askPath(false, QStringLiteral("Import route"),
                                     QStringLiteral("Routes (*.rtz *.rtzp *.gpx *.geojson *.json *.kml *.csv);;All files (*)"),
                                     QString());
        if (!path.isEmpty())
            importRoute(path);
    });
    file->addAction(QStringLiteral("&Export selected route…"), QKeySequence(Qt::CTRL | Qt::Key_E), this, [this] {
        const QString path = askPath(true, QStringLiteral("Export route"),
                                     QStringLiteral("RTZ for ECDIS (*.rtz);;GPX (*.gpx);;GeoJSON (*.geojson);;KML (*.kml);;CSV (*.csv)"),
                                     QStringLiteral("rtz"));
        if (!path.isEmpty())
            exportRoute(path);
    });
    file->addAction(QStringLiteral("Export map as &PNG…"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_P), this, [this] {
        const QString path = askPath(true, QStringLiteral("Export map"), QStringLiteral("PNG image (*.png)"), QStringLiteral("png"));
        if (!path.isEmpty())
            exportMapPng(path);
    });
    file->addAction(QStringLiteral("Export map as S&VG…"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_V), this, [this] {
        const QString path = askPath(true, QStringLiteral("Export map"), QStringLiteral("SVG drawing (*.svg)"), QStringLiteral("svg"));
        if (!path.isEmpty())
            exportMapSvg(path);
    });
    file->addSeparator();
    file->addAction(QStringLiteral("&Quit"), QKeySequence::Quit, this, &QWidget::close);
}

QString MainWindow::askPath(bool save, const QString& title, const QString& filter, const QString& suffix)
{
    QSettings settings;
    const QString dir = settings.value(QStringLiteral("files/lastDir")).toString();
    QString path = save ? QFileDialog::getSaveFileName(this, title, dir, filter)
                        : QFileDialog::getOpenFileName(this, title, dir, filter);
    if (path.isEmpty())
        return path;
    if (save && !suffix.isEmpty() && QFileInfo(path).suffix().isEmpty())
        path += QLatin1Char('.') + suffix;
    settings.setValue(QStringLiteral("files/lastDir"), QFileInfo(path).absolutePath());
    return path;
}

bool MainWindow::openVoyageFile(const QString& path)
{
    try {
        const nlohmann::json doc = core::readVoyageFile(path.toStdString());
        core::Voyage v = core::voyageFromJson(doc, path.toStdString());
        // Data files named relative to the voyage file are found beside it, as the CLI does.
        v.baseDirectory = QFileInfo(path).absolutePath().toStdString();
        voyagePanel_->setVoyage(v);
        state_.setVoyagePath(path.toStdString());
        // Preview what the panel now says (data paths made absolute), so
        // that editing it later does not read the same files again.
        const auto shown = voyagePanel_->voyage();
        const QString environmentError = updatePreview(shown ? *shown : v);
        map_->resetView();
        setStale(state_.plan() != nullptr);
        if (!environmentError.isEmpty()) {
            // The voyage is open and can be mended on the panel, but its weather cannot be read.
            showError(QStringLiteral("Open voyage"),
                      QStringLiteral("%1: opened, but its environment cannot be used: %2").arg(path, environmentError));
            return false;
        }
        showStatus(QStringLiteral("Opened %1").arg(path), 5000);
        return true;
    } catch (const std::exception& e) {
        const QString why = QString::fromStdString(e.what());
        showError(QStringLiteral("Open voyage"),
                  why.contains(path) ? why : QStringLiteral("%1: %2").arg(path, why));
        return false;
    }
}

bool MainWindow::saveVoyageFile(const QString& path)
{
    QStringList problems;
    const auto v = voyagePanel_->voyage(&problems);
    if (!v) {
        showError(QStringLiteral("Save voyage"),
                  QStringLiteral("%1: not saved, the voyage is not valid:\n• %2").arg(path, problems.join(QStringLiteral("\n• "))));
        return false;
    }
    try {
        core::writeFileAtomically(path.toStdString(), core::voyageToJson(*v).dump(2) + "\n");
    } catch (const std::exception& e) {
        const QString why = QString::fromStdString(e.what());
        showError(QStringLiteral("Save voyage"), why.contains(path) ? why : QStringLiteral("%1: %2").arg(path, why));
        return false;
    }
    state_.setVoyagePath(path.toStdString());
    showStatus(QStringLiteral("Saved %1").arg(path), 5000);
    return true;
}

core::Route MainWindow::routeForBridge(const core::Route& route, const core::StrategyResult& result) const
{
    // A planned row is reduced only as far as its evaluation (as passage-cli
    // evaluate sails the file) keeps to the plan; an imported one was not
    // planned here and has no plan to hold to.
    const auto& plan = state_.plan();
    const auto& planner = state_.planner();
    const core::StrategyResult* planned =
        plan && planner && result.importedName.empty() ? plan->find(result.name()) : nullptr;
    if (!planned)
        return core::reduceWaypoints(route);
    core::BridgeCheck check;
    check.voyage = &plan->voyage;
    check.environment = planner->environment();
    return core::reduceForBridge(route, *planned, core::ReductionSettings{}, check);
}

bool MainWindow::exportRoute(const QString& path)
{
    const std::shared_ptr<const core::Plan>& shown = state_.shownPlan();
    const core::StrategyResult* r = shown ? shown->find(results_->selectedStrategy()) : nullptr;
    if (!r) {
        showError(QStringLiteral("Export route"), QStringLiteral("%1: nothing to export; optimise first").arg(path));
        return false;
    }
    const auto format = core::routeFormatForPath(path.toStdString());
    if (!format) {
        showError(QStringLiteral("Export route"),
                  QStringLiteral("%1: unknown route format; use .rtz, .gpx, .geojson, .kml or .csv").arg(path));
        return false;
    }
    try {
        core::Route route = core::routeFromResult(*r, r->name(), shown->voyage.departureTimeText());
        route.ship = shown->voyage.ship.name;
        // A bridge (ECDIS) wants few waypoints; the analysis formats keep every leg.
        const bool bridge = *format == core::RouteFormat::Rtz10 || *format == core::RouteFormat::Rtz11
            || *format == core::RouteFormat::Rtz12 || *format == core::RouteFormat::Gpx;
        core::writeRoute(bridge ? routeForBridge(route, *r) : route, *format, path.toStdString());
    } catch (const std::exception& e) {
        const QString why = QString::fromStdString(e.what());
        showError(QStringLiteral("Export route"), why.contains(path) ? why : QStringLiteral("%1: %2").arg(path, why));
        return false;
    }
    showStatus(QStringLiteral("Exported %1").arg(path), 5000);
    return true;
}

bool MainWindow::importRoute(const QString& path)
{
    const QString title = QStringLiteral("Import route");
    if (job_->isEvaluating()) {
        showError(title, QStringLiteral("%1: not imported; another route is still being evaluated").arg(path));
        return false;
    }
    QStringList problems;
    const auto v = voyagePanel_->voyage(&problems);
    if (!v) {
        showError(title, QStringLiteral("%1: not evaluated, the voyage is not valid:\n• %2")
                             .arg(path, problems.join(QStringLiteral("\n• "))));
        return false;
    }
    return evaluateImport(path, *v);
}

bool MainWindow::evaluateImport(const QString& path, const core::Voyage& voyage)
{
    const QString title = QStringLiteral("Import route");
    std::vector<core::LatLon> track;
    try {
        const core::Route route = core::readRoute(path.toStdString());
        for (const core::RouteWaypoint& w : route.waypoints)
            track.push_back(w.position);
    } catch (const std::exception& e) {
        const QString why = QString::fromStdString(e.what());
        showError(title, why.contains(path) ? why : QStringLiteral("%1: %2").arg(path, why));
        return false;
    }
    state_.setImportVoyage(voyage);
    const QString label = QStringLiteral("imported: %1").arg(QFileInfo(path).fileName());
    if (!job_->startEvaluation(voyage, std::move(track), label, path)) {
        showError(title, QStringLiteral("%1: the evaluation could not start").arg(path));
        return false;
    }
    showStatus(QStringLiteral("Evaluating %1…").arg(label));
    return true;
}

void MainWindow::onRouteEvaluated(const EvaluationOutcome& out)
{
    if (!out.ok()) {
        showError(QStringLiteral("Import route"), out.error);
        emit routeImported(false);
        evaluateNextReimport();
        return;
    }
    // Importing the same file name again replaces the earlier evaluation.
    const std::string name = out.result->name();
    state_.addImported(out.result, out.path.toStdString());
    showPlan();
    results_->selectStrategy(name);
    state_.setSelectedStrategy(results_->selectedStrategy());
    map_->setSelectedStrategy(state_.selectedStrategy());
    const QString fuel = out.result->feasible ? QStringLiteral("%1 t").arg(out.result->fuel_t, 0, 'f', 1)
                                              : QString::fromStdString(out.result->infeasibleReason);
    showStatus(QStringLiteral("Evaluated %1: %2 in %3 s").arg(out.label, fuel).arg(out.elapsed_s, 0, 'f', 2),
                             10000);
    emit routeImported(true);
    evaluateNextReimport();
}

bool MainWindow::exportMapPng(const QString& path)
{
    const QImage image = map_->renderNow();
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        showError(QStringLiteral("Export map"), QStringLiteral("%1: cannot write: %2").arg(path, file.errorString()));
        return false;
    }
    QImageWriter writer(&file, "png");
    if (!writer.write(image) || !file.commit()) {
        showError(QStringLiteral("Export map"),
                  QStringLiteral("%1: could not be saved: %2").arg(path, writer.errorString() + file.errorString()));
        return false;
    }
    showStatus(QStringLiteral("Exported %1").arg(path), 5000);
    return true;
}

bool MainWindow::exportMapSvg(const QString& path)
{
    MapScene scene = map_->scene();
    scene.viewport.setSize(map_->size());
    QBuffer buffer;
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator svg;
    svg.setOutputDevice(&buffer);
    svg.setSize(scene.viewport.size());
    svg.setViewBox(QRect(QPoint(0, 0), scene.viewport.size()));
    svg.setResolution(96);
    svg.setTitle(QStringLiteral("Passage map"));
    svg.setDescription(QStringLiteral("%1 → %2")
                           .arg(QString::fromStdString(scene.departure.name), QString::fromStdString(scene.arrival.name)));
    QPainter painter(&svg);
    MapRenderer::paint(painter, scene);
    painter.end();
    try {
        core::writeFileAtomically(path.toStdString(), buffer.data().toStdString());
    } catch (const std::exception& e) {
        const QString why = QString::fromStdString(e.what());
        showError(QStringLiteral("Export map"), why.contains(path) ? why : QStringLiteral("%1: %2").arg(path, why));
        return false;
    }
    showStatus(QStringLiteral("Exported %1").arg(path), 5000);
    return true;
}

} // namespace passage::ui
