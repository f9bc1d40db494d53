"""What a node's timers and threads raise as the node stops is no error then."""
import functools

import rospy


def quiet_at_shutdown(fn):
    """Wraps a timer callback, a thread's loop or a call made from one: rospy's exceptions (a publish to
    a topic already closed, a service call cut off, an interrupted sleep) pass silently once the node is
    shutting down, so that the log's last lines are no traceback; before that they are raised as ever.
    (ROSInterruptException is a ROSException; rospy.ServiceException is not.)"""
    @functools.wraps(fn)
    def wrapped(*args, **kwargs):
        try:
            return fn(*args, **kwargs)
        except (rospy.ROSException, rospy.ServiceException):
            if not rospy.is_shutdown():
                raise
            return None
    return wrapped
