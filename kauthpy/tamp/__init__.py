"""Task-and-motion planning: the action-plugin API (protocol) and plugin discovery (actions)."""

from .actions import (ActionDir, ActionPlugin, ActionPluginError, ActionRegistry, action_search_path,
                      builtin_dir, check_actions, check_plugin, load_actions, run_plugin)
from .protocol import (Action, ActionContext, ActionResult, ActionStatus, GroundAction, Issue, Motion,
                       MotionService, Segment, WorldChange, WorldState)

__all__ = ["Action", "ActionContext", "ActionDir", "ActionPlugin", "ActionPluginError", "ActionRegistry",
           "ActionResult", "ActionStatus", "GroundAction", "Issue", "Motion", "MotionService", "Segment",
           "WorldChange", "WorldState", "action_search_path", "builtin_dir", "check_actions",
           "check_plugin", "load_actions", "run_plugin"]
