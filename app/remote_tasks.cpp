#include "app/remote_tasks.h"

#include "calibration/remote_evaluation.h"
#include "campaign/campaign_run.h"
#include "diagnosis/remote_candidate_evaluation.h"

namespace forkbench::app {

RemoteHandlers remoteTaskHandlers() {
    return {{kCampaignCaseTask, runCampaignCaseTask},
            {kCalibrationEvaluationTask, runCalibrationEvaluationTask},
            {kCandidateEvaluationTask, runCandidateEvaluationTask}};
}

}  // namespace forkbench::app
