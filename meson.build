project('pysph_f', 'fortran', 'c',
  version: '0.1.0',
  license: 'BSD-3-Clause',
  meson_version: '>= 1.1',
  default_options: ['buildtype=release', 'warning_level=1', 'fortran_std=f2008'])

py = import('python').find_installation(pure: false)
openmp = dependency('openmp')

if get_option('native_arch')
  add_project_arguments('-march=native', language: 'fortran')
endif

# Meson does not track cpp #include for gfortran (its depfiles are disabled there),
# so the files that include templates are compiled from copies that depend on
# the templates: editing a template rebuilds them.
core_templates = files(
  'fortran/core/sph_kernel_functions.inc',
  'fortran/core/sph_stencil_pairs.inc',
  'fortran/core/sph_rates_kernel_passes.inc',
  'fortran/core/sph_rates_loop.inc',
  'fortran/core/sph_rates_loop_set.inc',
  'fortran/core/sph_rates_undefine.inc',
  'fortran/core/sph_rates_set_names.inc',
  'fortran/core/sph_rates_set_unnames.inc',
  'fortran/core/sph_rates_dispatch_set.inc',
)
templated_sources = []
foreach name : ['sph_kernels.F90', 'sph_rates.F90', 'sph_density_filter.F90',
                'sph_probes.F90', 'sph_free_surface.F90', 'sph_shifting.F90',
                'sph_diagnostics.F90', 'sph_timing.F90']
  templated_sources += custom_target(name,
    input: 'fortran/core' / name,
    output: name,
    command: [py, '-c', 'import shutil, sys; shutil.copyfile(sys.argv[1], sys.argv[2])',
              '@INPUT@', '@OUTPUT@'],
    depend_files: core_templates)
endforeach

core_sources = templated_sources + files(
  'fortran/core/sph_kinds.f90',
  'fortran/core/sph_codes.f90',
  'fortran/core/sph_eos.f90',
  'fortran/core/sph_scheme.f90',
  'fortran/core/sph_particles.f90',
  'fortran/core/sph_cell_list.f90',
  'fortran/core/sph_stop_signal.f90',
  'fortran/core/sph_section.f90',
  'fortran/core/sph_motion.f90',
  'fortran/core/sph_loads.f90',
  'fortran/core/sph_absorbing_layer.f90',
  'fortran/core/sph_integrator.f90',
  'fortran/core/sph_facade.f90',
)
core_includes = include_directories('fortran/core')

# The core knows nothing of Python: one static library, linked by the extension
# and by the standalone test driver.
core_lib = static_library('sph_core', core_sources,
  include_directories: core_includes,
  dependencies: openmp,
  pic: true)

numpy_include = run_command(py, ['-c', 'import numpy; print(numpy.get_include())'],
  check: true).stdout().strip()
f2py_include = run_command(py, ['-c', 'import numpy.f2py; print(numpy.f2py.get_include())'],
  check: true).stdout().strip()
numpy_and_f2py = declare_dependency(
  compile_args: ['-I' + numpy_include, '-I' + f2py_include])

api_source = files('fortran/api/sph_api.f90')
core_wrappers = custom_target('_core_wrappers',
  input: api_source,
  output: ['_coremodule.c', '_core-f2pywrappers.f'],
  command: [py, '-m', 'numpy.f2py', '@INPUT@', '-m', '_core', '--lower',
            '--build-dir', '@OUTDIR@'])

py.extension_module('_core',
  [api_source, core_wrappers, f2py_include / 'fortranobject.c'],
  link_with: core_lib,
  dependencies: [py.dependency(), numpy_and_f2py, openmp],
  subdir: 'pysph_f',
  install: true)

# The whole Python package, and the built-in case files as package data.
install_subdir('pysph_f', install_dir: py.get_install_dir(),
  exclude_directories: ['__pycache__'], exclude_files: ['_revision.py.in'])

# The git revision of the build, recorded in every output file ('unknown' outside git).
vcs_tag(input: 'pysph_f/_revision.py.in', output: '_revision.py',
  command: ['git', 'describe', '--always', '--dirty', '--abbrev=40'],
  fallback: 'unknown',
  install: true, install_dir: py.get_install_dir() / 'pysph_f')
# The core's integer codes for Python, read from the one file that defines them.
custom_target('_codes',
  input: ['fortran/codes_to_python.py', 'fortran/core/sph_codes.f90'],
  output: '_codes.py',
  command: [py, '@INPUT0@', '@INPUT1@', '@OUTPUT@'],
  install: true,
  install_dir: py.get_install_dir() / 'pysph_f')
install_subdir('cases', install_dir: py.get_install_dir() / 'pysph_f',
  exclude_directories: ['__pycache__'])

fortran_tests = executable('sph_core_tests',
  'fortran/tests/test_driver.f90',
  include_directories: core_includes,
  link_with: core_lib,
  dependencies: openmp)
test('fortran core', fortran_tests, timeout: 300)
