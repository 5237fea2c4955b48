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
    void setPlan(std::shared_ptr<const core::Plan> plan, std::shared_ptr<const core::Planner> planner);

    /// The voyage an import is evaluated with, remembered when it starts:
    /// the shown plan's voyage while there is no plan.
    const std::optional<core::Voyage>& importVoyage() const { return importVoyage_; }
    void setImportVoyage(const core::Voyage& voyage) { importVoyage_ = voyage; }
    /// The evaluations of the imported routes, in import order.
    const std::vector<std::shared_ptr<const core::StrategyResult>>& imported() const { return imported_; }
    /// Adds an evaluation; one of the same name (the same file) is replaced.
    void addImported(std::shared_ptr<const core::StrategyResult> result);

    /// The plan's results followed by the imported routes' (with relative
    /// fuel against the plan's reference); null when there is neither.
    /// Composed again by setPlan() and addImported().
    const std::shared_ptr<const core::Plan>& shownPlan() const { return shownPlan_; }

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
    std::optional<core::Voyage> importVoyage_;
    std::vector<std::shared_ptr<const core::StrategyResult>> imported_;
    std::shared_ptr<const core::Plan> shownPlan_;
    bool stale_ = false;
    std::string selectedStrategy_;
    double time_h_ = 0.0;
};

} // namespace passage::ui
