# Debian packages of handpick (cpack -G DEB in a build dir; deploy/ci/package.sh tests them):
#   handpick-common    Cyclone DDS profiles, reference configs, README and docs/ (architecture all)
#   handpick-robot     robot_server and the robot-side tools, /etc/handpick/robot.pbtxt,
#                      handpick-robot.service, the udev rule of the Dynamixel adapter
#   handpick-operator  operator_station, handpick-monitor and the hand tools,
#                      /etc/handpick/operator.pbtxt, handpick-operator.service
# Programs join robot or operator by their folder (handpick_install_component); library
# dependencies come from dpkg-shlibdeps. Paths: /usr/bin, /usr/share/handpick, /etc/handpick,
# /lib/systemd/system and /lib/udev/rules.d as Debian 12 places them.
set(HANDPICK_PACKAGING_DIR ${CMAKE_CURRENT_LIST_DIR})
set(HANDPICK_DATA_DESTINATION ${CMAKE_INSTALL_DATADIR}/handpick)

# Data both packages use: every shipped DDS profile and the full default configs as reference.
file(GLOB HANDPICK_DDS_PROFILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/deploy/dds/*.xml)
install(FILES ${HANDPICK_DDS_PROFILES} DESTINATION ${HANDPICK_DATA_DESTINATION}/dds
        COMPONENT common)
install(FILES ${PROJECT_SOURCE_DIR}/deploy/config/robot.default.pbtxt
              ${PROJECT_SOURCE_DIR}/deploy/config/operator.default.pbtxt
              ${PROJECT_SOURCE_DIR}/deploy/config/camera.default.pbtxt
        DESTINATION ${HANDPICK_DATA_DESTINATION}/config COMPONENT common)
# The DDS Security material generator (deploy/security/), for the machines that make the CA.
if(EXISTS ${PROJECT_SOURCE_DIR}/deploy/security/make-identities.sh)
  install(PROGRAMS ${PROJECT_SOURCE_DIR}/deploy/security/make-identities.sh
          DESTINATION ${HANDPICK_DATA_DESTINATION}/security COMPONENT common)
endif()
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/handpick-common
        COMPONENT common)
# The README links into docs/: the same layout beside it, so the links work where installed.
file(GLOB HANDPICK_DOC_PAGES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md)
install(FILES ${HANDPICK_DOC_PAGES} DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/handpick-common/docs
        COMPONENT common)

# handpick_package_side(COMPONENT UNIT [SYSTEM_USER user] [UDEV_RULE file]): the site config,
# environment file and unit of one side, and its maintainer scripts (one template for both).
function(handpick_package_side component unit)
  cmake_parse_arguments(ARG "" "SYSTEM_USER;UDEV_RULE" "" ${ARGN})
  set(package handpick-${component})
  install(FILES ${HANDPICK_PACKAGING_DIR}/etc/handpick/${component}.pbtxt
          DESTINATION /etc/handpick COMPONENT ${component})
  install(FILES ${HANDPICK_PACKAGING_DIR}/default/${package} DESTINATION /etc/default
          COMPONENT ${component})
  install(FILES ${PROJECT_SOURCE_DIR}/deploy/systemd/${unit} DESTINATION /lib/systemd/system
          COMPONENT ${component})
  set(udev_file "")
  if(ARG_UDEV_RULE)
    install(FILES ${PROJECT_SOURCE_DIR}/deploy/udev/${ARG_UDEV_RULE} DESTINATION /lib/udev/rules.d
            COMPONENT ${component})
    set(udev_file /lib/udev/rules.d/${ARG_UDEV_RULE})
  endif()
  set(control_dir ${PROJECT_BINARY_DIR}/packaging/${package})
  set(HANDPICK_PACKAGE ${package})
  set(HANDPICK_UNIT ${unit})
  set(HANDPICK_SYSTEM_USER ${ARG_SYSTEM_USER})
  set(HANDPICK_UDEV_RULE ${udev_file})
  foreach(script postinst prerm postrm)
    configure_file(${HANDPICK_PACKAGING_DIR}/maintainer/${script}.in ${control_dir}/${script}
                   @ONLY FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ
                   GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  endforeach()
  # Files under /etc are conffiles: dpkg keeps the admin's edits on upgrade and asks.
  file(WRITE ${control_dir}/conffiles
       "/etc/handpick/${component}.pbtxt\n/etc/default/${package}\n")
  string(TOUPPER ${component} upper)
  set(CPACK_DEBIAN_${upper}_PACKAGE_CONTROL_EXTRA
      ${control_dir}/conffiles ${control_dir}/postinst ${control_dir}/prerm ${control_dir}/postrm
      PARENT_SCOPE)
endfunction()

handpick_package_side(robot handpick-robot.service SYSTEM_USER handpick
                      UDEV_RULE 99-handpick-dynamixel.rules)
handpick_package_side(operator handpick-operator.service)
# The camera process ships with the robot side, its unit not enabled on install.
install(FILES ${PROJECT_SOURCE_DIR}/deploy/systemd/handpick-camera.service
        DESTINATION /lib/systemd/system COMPONENT robot)
install(FILES ${HANDPICK_PACKAGING_DIR}/etc/handpick/camera.pbtxt DESTINATION /etc/handpick
        COMPONENT robot)
install(FILES ${HANDPICK_PACKAGING_DIR}/default/handpick-camera DESTINATION /etc/default
        COMPONENT robot)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME handpick)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "handpick maintainers <handpick@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR}/packages)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL common robot operator)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)

set(CPACK_DEBIAN_COMMON_PACKAGE_NAME handpick-common)
set(CPACK_DEBIAN_COMMON_PACKAGE_ARCHITECTURE all)
set(CPACK_COMPONENT_COMMON_DESCRIPTION
    "handpick shared files: Cyclone DDS profiles and reference configuration\n"
    "The LAN, Wi-Fi unicast and loopback Cyclone DDS profiles under /usr/share/handpick/dds\n"
    "and the documented built-in defaults of the robot and operator configurations.")

set(handpick_common_depends "handpick-common (= ${PROJECT_VERSION})")
set(CPACK_DEBIAN_ROBOT_PACKAGE_NAME handpick-robot)
# handpick-camera loads these GStreamer plugins at run time (no shared-library link, so
# shlibdeps cannot see them): -base videotestsrc and videoconvert, -good v4l2src and
# rtph264pay, -bad webrtcbin, -ugly x264enc, -nice the ICE elements.
set(CPACK_DEBIAN_ROBOT_PACKAGE_DEPENDS
    "${handpick_common_depends}, passwd, gstreamer1.0-plugins-base, gstreamer1.0-plugins-good, gstreamer1.0-plugins-bad, gstreamer1.0-plugins-ugly, gstreamer1.0-nice")
set(CPACK_DEBIAN_ROBOT_PACKAGE_RECOMMENDS "udev, systemd")
set(CPACK_COMPONENT_ROBOT_DESCRIPTION
    "handpick robot server: drives the harvesting arm from the operator's hand\n"
    "robot_server (IK, motion limits, harvest sequence, safety supervisor, Dynamixel and\n"
    "simulated servo bus), handpick-dxl (servo scan and setup), handpick-kinematics and\n"
    "handpick-virtual-bus, the systemd unit handpick-robot.service and a udev rule that sets\n"
    "the FTDI latency timer to 1 ms and links the adapter to /dev/handpick-dxl.")

set(CPACK_DEBIAN_OPERATOR_PACKAGE_NAME handpick-operator)
set(CPACK_DEBIAN_OPERATOR_PACKAGE_DEPENDS "${handpick_common_depends}")
set(CPACK_COMPONENT_OPERATOR_DESCRIPTION
    "handpick operator station and monitor: guide the harvesting arm by hand\n"
    "operator_station (Leap Motion, recorded or scripted hand, filters, mapping, gestures),\n"
    "handpick-monitor (live status, topic echo, statistics) and the hand tools handpick-hand\n"
    "and handpick-hand-eval.")

include(CPack)
