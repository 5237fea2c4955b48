#pragma once

#include "environment/Environment.h"
#include "plan/Planner.h"
#include "voyage/Voyage.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace passage::ui {

/// What the window knows about the planning, apart from its widgets: the
/// voyage file, the environment shown before a run and what it was made
/// from, the last plan and the planner that made it, the imported routes
/// and the voyage they were evaluated with, the plan the map and tables
/// show, the selected strategy, the time shown and whether the results are
/// stale. Qt-free (core types only), so its rules are tested without a
/// display; MainWindow keeps the widgets and forwards to it.
class PlanningState {
public:
    /// What the preview must do with its environment for a voyage.
    enum class EnvironmentChange {
        None,           ///< made from the same settings: keep it
        DepartureOnly,  ///< the same files, another departure time: shift the fields already read
        Settings,       ///< other settings: make it again
    };

    /// The voyage file last opened or saved; empty for a preset.
    const std::string& voyagePath() const { return voyagePath_; }
    void setVoyagePath(std::string path) { voyagePath_ = std::move(path); }

    const core::EnvironmentPtr& previewEnvironment() const { return previewEnvironment_; }
    EnvironmentChange environmentChange(const core::Voyage& voyage) const;
    /// Remembers `environment` as made from `voyage`.
    void setPreviewEnvironment(const core::Voyage& voyage, core::EnvironmentPtr environment);
    /// Forgets the preview environment, so the next voyage makes it again.
    void clearPreviewEnvironment();
    /// The time limit of the voyage last previewed, for the time bar before a run.
    double previewTimeLimit_h() const { return previewTimeLimit_h_; }
    void setPreviewTimeLimit_h(double hours) { previewTimeLimit_h_ = hours; }

    const std::shared_ptr<const core::Plan>& plan() const { return plan_; }
    const std::shared_ptr<const core::Planner>& planner() const { return planner_; }
    /// A finished run: its plan becomes current and is no longer stale.
    /// `voyage` is the voyage the run was given (the plan's own may keep
    /// solve settings of a reused passage); imports are compared with it.
    void setPlan(std::shared_ptr<const core::Plan> plan, std::shared_ptr<const core::Planner> planner,
                 std::optional<core::Voyage> voyage = std::nullopt);
    /// The voyage the current plan was run with, when known.
    const std::optional<core::Voyage>& planVoyage() const { return planVoyage_; }
    /// Forgets the plan (a failed run, or ports it no longer applies to);
    /// the imported routes stay.
    void clearPlan();

    /// The voyage an import is evaluated with, remembered when it starts:
    /// the shown plan's voyage while there is no plan.
    const std::optional<core::Voyage>& importVoyage() const { return importVoyage_; }
    void setImportVoyage(const core::Voyage& voyage) { importVoyage_ = voyage; }
    /// The evaluations of the imported routes, in import order.
    const std::vector<std::shared_ptr<const core::StrategyResult>>& imported() const { return imported_; }
    /// Adds an evaluation, made with importVoyage() (when set) of the file
    /// at `path`; one of the same name (the same file) is replaced.
    void addImported(std::shared_ptr<const core::StrategyResult> result, std::string path = {});

    /// An imported route and what it was evaluated with.
    struct ImportedRoute {
        std::shared_ptr<const core::StrategyResult> result;
        std::optional<core::Voyage> voyage;   ///< none: evaluated before voyages were remembered (tests)
        std::string path;                     ///< the route file, to evaluate it again
    };
    /// Removes the imported routes that were evaluated with another voyage
    /// than `voyage` (with `endsOnly`, with other departure or arrival
    /// positions) and returns them, so that the window can evaluate again
    /// those that still fit or say which were dropped. An import is never
    /// shown beside a plan of a voyage it was not evaluated with.
    std::vector<ImportedRoute> takeImportsNotFor(const core::Voyage& voyage, bool endsOnly);

    /// The plan's results followed by the imported routes', with relative
    /// fuel against relativeFuelBaseline() (none for an import evaluated
    /// with another voyage than planVoyage()); null when there is neither.
    /// Composed again by setPlan(), clearPlan(), addImported() and
    /// takeImportsNotFor().
    const std::shared_ptr<const core::Plan>& shownPlan() const { return shownPlan_; }
    /// The name of the row relative fuel is against in shownPlan(): the
    /// great circle at fixed rpm when it was sailed (the plan's reference);
    /// when it was not, the base route at fixed speed, else the planned
    /// row with least fuel. Empty when no planned row is feasible.
    const std::string& relativeFuelBaseline() const { return baseline_; }
    /// The row relative fuel is measured against in `plan` (see relativeFuelBaseline()); null when none.
    static const core::StrategyResult* relativeFuelBaselineOf(const core::Plan& plan);
    /// Whether two voyages are the same for an evaluation: every setting of
    /// the voyage file and the folder its relative paths start from.
    static bool sameVoyage(const core::Voyage& a, const core::Voyage& b);
    /// Whether two voyages start and end at the same positions.
    static bool sameEnds(const core::Voyage& a, const core::Voyage& b);

    /// Results are stale when the voyage changed after a run; never without a plan.
    bool stale() const { return stale_; }
    void setStale(bool stale) { stale_ = stale && plan_; }

    const std::string& selectedStrategy() const { return selectedStrategy_; }
    void setSelectedStrategy(std::string strategy) { selectedStrategy_ = std::move(strategy); }
    double time_h() const { return time_h_; }
    void setTime_h(double hours) { time_h_ = hours; }
    /// The hours the time bar spans: the plan's time limit (or the preview's
    /// before a run), stretched to the latest feasible ETA shown.
    double timeSpan_h() const;

    /// What environmentChange() compares: everything makeEnvironment() reads
    /// (the environment object, the folder relative file names start from)
    /// and, with `withDeparture`, the departure time.
    static std::string environmentKey(const core::Voyage& voyage, bool withDeparture);

private:
    void composeShownPlan();

    std::string voyagePath_;
    core::EnvironmentPtr previewEnvironment_;
    std::string previewEnvironmentKey_;
    std::string previewFilesKey_;
    double previewTimeLimit_h_ = 240.0;
    std::shared_ptr<const core::Plan> plan_;
    std::shared_ptr<const core::Planner> planner_;
    std::optional<core::Voyage> planVoyage_;
    std::optional<core::Voyage> importVoyage_;
    std::vector<ImportedRoute> importedRoutes_;
    std::vector<std::shared_ptr<const core::StrategyResult>> imported_;   ///< importedRoutes_' results
    std::shared_ptr<const core::Plan> shownPlan_;
    std::string baseline_;
    bool stale_ = false;
    std::string selectedStrategy_;
    double time_h_ = 0.0;
};

} // namespace passage::ui
