set(precisiondvr_gui_sources)
set(precisiondvr_gui_interfaces)
set(precisiondvr_ui_files)
if (PARAVIEW_USE_QT)
  # Restores for "Precision Volume" what ParaView 5.11 only does for the
  # stock "Volume" representation (colour array, scalar bar).
  paraview_plugin_add_auto_start(
    CLASS_NAME pqPrecisionVolumeBehavior
    STARTUP onStartup
    SHUTDOWN onShutdown
    INTERFACES autostart_interface
    SOURCES autostart_sources)
  list(APPEND precisiondvr_gui_interfaces ${autostart_interface})
  # Slow still frames in the background: poll, draw, progress and Cancel.
  paraview_plugin_add_auto_start(
    CLASS_NAME pqBackgroundStillFrames
    STARTUP onStartup
    SHUTDOWN onShutdown
    INTERFACES still_frames_interface
    SOURCES still_frames_sources)
  list(APPEND precisiondvr_gui_interfaces ${still_frames_interface})
  # The precision advisor: the error model's suggestion for the active data.
  paraview_plugin_add_dock_window(
    CLASS_NAME pqPrecisionAdvisorDock
    DOCK_AREA Right
    INTERFACES dock_interface
    SOURCES dock_sources)
  list(APPEND precisiondvr_gui_interfaces ${dock_interface})
  # The effective p of every stage, read-only in the properties panel.
  paraview_plugin_add_property_widget(
    KIND WIDGET
    TYPE "precision_dvr_effective_precisions"
    CLASS_NAME pqEffectivePrecisionsWidget
    INTERFACES effective_precisions_interface
    SOURCES effective_precisions_sources)
  list(APPEND precisiondvr_gui_interfaces ${effective_precisions_interface})
  # The stock Volume's settings in the Precision Volume's panel, and which
  # of them it refuses.
  paraview_plugin_add_property_widget(
    KIND GROUP_WIDGET
    TYPE "precision_dvr_stock_volume_settings"
    CLASS_NAME pqStockVolumeSettingsWidget
    INTERFACES stock_settings_interface
    SOURCES stock_settings_sources)
  list(APPEND precisiondvr_gui_interfaces ${stock_settings_interface})
  # A new SNR Error Landscape takes its input's transfer function.
  paraview_plugin_add_auto_start(
    CLASS_NAME pqSNRLandscapeBehavior
    STARTUP onStartup
    SHUTDOWN onShutdown
    INTERFACES landscape_autostart_interface
    SOURCES landscape_autostart_sources)
  list(APPEND precisiondvr_gui_interfaces ${landscape_autostart_interface})
  # The landscape's planned renders and time, before Apply.
  paraview_plugin_add_property_widget(
    KIND WIDGET
    TYPE "precision_dvr_landscape_plan"
    CLASS_NAME pqLandscapePlanWidget
    INTERFACES landscape_plan_interface
    SOURCES landscape_plan_sources)
  list(APPEND precisiondvr_gui_interfaces ${landscape_plan_interface})
  list(APPEND precisiondvr_gui_sources
    ${autostart_sources}
    ${still_frames_sources}
    ${dock_sources}
    ${effective_precisions_sources}
    ${stock_settings_sources}
    ${landscape_autostart_sources}
    ${landscape_plan_sources}
    pqBackgroundStillFrames.cxx pqBackgroundStillFrames.h
    pqEffectivePrecisionsWidget.cxx pqEffectivePrecisionsWidget.h
    # The advisor dock: the view and its controller, its model and scene,
    # the jobs and their controller, the chart, the audit panel.
    pqPrecisionAdvisorDock.cxx pqPrecisionAdvisorDock.h
    pqPrecisionAdvisorModel.cxx pqPrecisionAdvisorModel.h
    pqPrecisionAdvisorScene.cxx pqPrecisionAdvisorScene.h
    pqPrecisionJob.h
    pqPrecisionJobController.cxx pqPrecisionJobController.h
    pqPrecisionFitJob.cxx pqPrecisionFitJob.h
    pqPrecisionCompareJob.cxx pqPrecisionCompareJob.h
    pqPrecisionAuditJob.cxx pqPrecisionAuditJob.h
    pqPrecisionAdvisorChart.cxx pqPrecisionAdvisorChart.h
    pqPrecisionAuditPanel.cxx pqPrecisionAuditPanel.h
    pqPrecisionFrameCosts.cxx pqPrecisionFrameCosts.h
    pqTestProbe.cxx pqTestProbe.h
    pqLandscapeAbortGate.cxx pqLandscapeAbortGate.h
    pqLandscapePlanWidget.cxx pqLandscapePlanWidget.h
    pqPrecisionTransferFunction.cxx pqPrecisionTransferFunction.h
    pqPrecisionVolumeBehavior.cxx pqPrecisionVolumeBehavior.h
    pqReferenceComparison.cxx pqReferenceComparison.h
    pqSNRLandscapeBehavior.cxx pqSNRLandscapeBehavior.h
    pqStockVolumeSettingsWidget.cxx pqStockVolumeSettingsWidget.h)
  # The dock's views are laid out in .ui files (ParaView's DockWidget example).
  set(precisiondvr_ui_files
    UI/pqPrecisionAdvisorDock.ui UI/pqPrecisionAdvisorChart.ui UI/pqPrecisionAuditPanel.ui)
  list(APPEND CMAKE_AUTOUIC_SEARCH_PATHS "${CMAKE_CURRENT_SOURCE_DIR}/UI")
endif ()

# Where the plugin's installation is (its prefix, the command line, the
# Python packages), from the plugin's own file and the relative layout.
list(APPEND precisiondvr_gui_sources PrecisionDVRInstallation.cxx PrecisionDVRInstallation.h)
set_property(SOURCE PrecisionDVRInstallation.cxx APPEND PROPERTY COMPILE_DEFINITIONS
  "PRECISIONDVR_PLUGIN_DESTINATION=\"${PRECISIONDVR_PLUGIN_DESTINATION}\""
  "PRECISIONDVR_COMMAND_LINE=\"${CMAKE_INSTALL_BINDIR}/precision-dvr\""
  "PRECISIONDVR_PYTHON_DESTINATION=\"${PRECISIONDVR_PYTHON_DESTINATION}\""
  "PRECISIONDVR_DATA_DESTINATION=\"${PRECISIONDVR_DATA_DESTINATION}\"")

paraview_add_plugin(PrecisionDVR
  VERSION "${PROJECT_VERSION}"
  MODULES PrecisionDVR::Filters PrecisionDVR::IO PrecisionDVR::Rendering PrecisionDVR::Landscape PrecisionDVR::Audit
    PrecisionDVR::Representations
  SERVER_MANAGER_XML PrecisionDVRSettings.xml PrecisionDVRSources.xml PrecisionDVRReaders.xml PrecisionDVRLandscape.xml
    PrecisionDVRRepresentations.xml PrecisionDVRAdvisorHelpers.xml
  UI_INTERFACES ${precisiondvr_gui_interfaces}
  UI_FILES ${precisiondvr_ui_files}
  SOURCES ${precisiondvr_gui_sources}
  XML_DOCUMENTATION OFF)

if (PARAVIEW_USE_QT)
  target_link_libraries(PrecisionDVR PRIVATE
    ParaView::pqApplicationComponents ParaView::pqCore ParaView::RemotingViews VTK::jsoncpp PrecisionDVR::Landscape
    VTK::ChartsCore VTK::GUISupportQt VTK::RenderingContext2D VTK::ViewsContext2D
    PrecisionDVR::Filters PrecisionDVR::Rendering PrecisionDVR::Representations VTK::IOXML)
endif ()
