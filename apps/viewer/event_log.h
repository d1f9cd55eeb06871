#pragma once

#include <string>

class vtkRenderWindowInteractor;

namespace grabcut3d::viewer {

/// Plays the vtkInteractorEventRecorder log `path` on `interactor`, event by event, and returns
/// when it is done (observers of the interactor see each event as it is played).
void replayEventLog(vtkRenderWindowInteractor* interactor, const std::string& path);

/// Runs the interactive session (interactor->Start()) while recording its events; the log
/// appears whole at `path` when the session ends (a quit key is not recorded).
void recordSession(vtkRenderWindowInteractor* interactor, const std::string& path);

}  // namespace grabcut3d::viewer
