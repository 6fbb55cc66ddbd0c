import os

import pytest


@pytest.fixture(scope="session")
def data_dir():
    return os.environ.get("VI_TEST_DATA_DIR", os.path.join(os.path.dirname(__file__), "..", "Data"))


class Messages:
    """Collects the error and warning events of VTK objects."""

    def __init__(self):
        self.errors = []
        self.warnings = []

    def watch(self, obj):
        obj.AddObserver("ErrorEvent", lambda o, e: self.errors.append(e))
        obj.AddObserver("WarningEvent", lambda o, e: self.warnings.append(e))
        return obj


@pytest.fixture
def messages():
    return Messages()
