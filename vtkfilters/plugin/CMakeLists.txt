# The ParaView plugin: client-server wrapping of ISPH2::Filters (built once, above) plus
# the server-manager XML. XML_DOCUMENTATION needs Qt's xmlpatterns, which we do not need.
paraview_add_plugin(ISPH2
  VERSION "${PROJECT_VERSION}"
  MODULES ISPH2::Filters
  SERVER_MANAGER_XML ISPH2Filters.xml
  XML_DOCUMENTATION OFF)
