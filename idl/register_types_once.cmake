# cmake -DDIR=<gen/pkg> -DTYPES=A,B -P register_types_once.cmake
# fastddsgen 2.3.0 (-typeobject) makes every constructor of a generated message call
# register<File>Types(), which adds each type's TypeObject to Fast DDS's TypeObjectFactory again:
# map lookups by type name under the factory's lock, for every sample constructed or deserialized
# (a LockstepReport's nested writers and readers included). Profiled 2026-12-21 on
# deployments/sim.pbtxt in lockstep (perf record -a), the factory's functions took 9 % of all
# samples across the components, on the 1 kHz paths. The types are registered once per process
# anyway (ajar::msgs::register_all_type_objects, when a participant is made); this script makes
# each generated register<File>Types() do its work on its first call only (a function-local
# static: thread-safe, one load afterwards).
string(REPLACE "," ";" _types "${TYPES}")
foreach(_type IN LISTS _types)
  set(_file ${DIR}/${_type}TypeObject.cxx)
  file(READ ${_file} _text)
  set(_marker "register${_type}Types_every_time")
  string(FIND "${_text}" "${_marker}" _done)
  if(_done GREATER -1)
    continue()
  endif()
  set(_head "void register${_type}Types()\n{\n")
  string(FIND "${_text}" "${_head}" _at)
  if(_at EQUAL -1)
    # A fastddsgen that writes the registration differently: check it by hand, then update this.
    message(FATAL_ERROR "${_file}: the register${_type}Types() definition this script wraps is not there")
  endif()
  string(REPLACE "${_head}"
    "static void ${_marker}();\n\n// Once per process (idl/register_types_once.cmake).\nvoid register${_type}Types()\n{\n    static const bool registered = (${_marker}(), true);\n    (void)registered;\n}\n\nstatic void ${_marker}()\n{\n"
    _text "${_text}")
  file(WRITE ${_file} "${_text}")
endforeach()
