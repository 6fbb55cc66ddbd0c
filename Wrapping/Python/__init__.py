"""VirtualIntervention: virtual stents, stent grafts and bypass grafts on
patient-specific vessel surfaces, as VTK filters.

    import vtk
    import virtualintervention as vi
    phantom = vi.vtkVesselPhantomSource()
"""
# The wrapped classes derive from VTK's algorithms: load those first.
import vtkmodules.vtkCommonExecutionModel  # noqa: F401

from .VirtualInterventionFilters import *  # noqa: F401,F403
