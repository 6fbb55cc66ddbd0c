# The ParaView plugin: the Filters module built against ParaView's own VTK,
# with one server-manager proxy per public filter, the XML grouped by the
# domain of Filters/ the classes live in.
paraview_add_plugin(VirtualIntervention
  VERSION            "${PROJECT_VERSION}"
  MODULES            VirtualIntervention::Filters
  MODULE_FILES       "${PROJECT_SOURCE_DIR}/Filters/vtk.module"
  SERVER_MANAGER_XML Sources.xml Core.xml Centerlines.xml Cutting.xml Devices.xml Booleans.xml Flow.xml Struts.xml
  XML_DOCUMENTATION  OFF)
