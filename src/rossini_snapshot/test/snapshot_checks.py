"""Helpers shared by rossini_snapshot's rostest checkers (PNG reading, service calls, waits)."""
import os
import time

import matplotlib
matplotlib.use("Agg")
import matplotlib.image  # noqa: E402
import numpy  # noqa: E402
import rospy  # noqa: E402
from rossini_msgs.srv import Snapshot  # noqa: E402

#: rossini_ros/topics.h kSnapshotService (C++ only; the .test files remap this name for a second renderer)
SNAPSHOT_SERVICE = "/snapshot/render"
SERVICE_TIMEOUT = 60.0  # [s] wall: a renderer starts Xvfb, Ogre and loads its configuration


def read_png(path):
    """RGB image as an (height, width, 3) uint8 array."""
    image = matplotlib.image.imread(path)
    if image.dtype != numpy.uint8:
        image = numpy.round(image * 255.0).astype(numpy.uint8)
    return image[:, :, :3]


def snapshot(service, path, width=0, height=0, view=""):
    """Calls a Snapshot service once it is available; returns the response."""
    rospy.wait_for_service(service, timeout=SERVICE_TIMEOUT)
    return rospy.ServiceProxy(service, Snapshot)(path=path, width=width, height=height, view=view)


def wait_until(condition, timeout, poll=0.05, each=None):
    """Waits (wall time) until condition() holds; calls each() before every check. Returns condition()."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if each:
            each()
        if condition():
            return True
        time.sleep(poll)
    return condition()


def file_ready(path):
    """True once path exists and is non-empty."""
    return os.path.isfile(path) and os.path.getsize(path) > 0
