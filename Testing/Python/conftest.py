import os

import pytest
import vtk


@pytest.fixture(scope="session")
def data_dir():
    return os.environ.get("VI_TEST_DATA_DIR", os.path.join(os.path.dirname(__file__), "..", "Data"))


class Messages:
    """Collects the error and warning sentences of VTK objects."""

    def __init__(self):
        self.errors = []
        self.warnings = []

    def watch(self, obj):
        @vtk.calldata_type(vtk.VTK_STRING)
        def on_error(caller, event, text):
            self.errors.append(text)

        @vtk.calldata_type(vtk.VTK_STRING)
        def on_warning(caller, event, text):
            self.warnings.append(text)

        obj.AddObserver("ErrorEvent", on_error)
        obj.AddObserver("WarningEvent", on_warning)
        return obj


@pytest.fixture
def messages():
    return Messages()
