! The only file f2py reads: plain subroutines with C-typed scalars and 1-D arrays.
! Each one copies its arguments into the core's derived types, calls the core, and
! copies results back. Particles come back in cell order, with `id` permuted along.

subroutine advance(n, x, y, u, v, rho, p, m, x_ref, y_ref, normal_x, normal_y, kind, id, &
                   kernel, h, c0, rho0, gamma, gravity_x, gravity_y, alpha, &
                   diffusion, delta, reinit, reinit_every, cfl, force_cfl, &
                   box_lo_x, box_lo_y, box_hi_x, box_hi_y, periodic_x, periodic_y, &
                   motion_law, motion_params, ramp_shape, n_table, table_t, table_q, &
                   n_probes, n_probe_slots, probe_kind, probe_x, probe_y, probe_param, &
                   probe_interval, &
                   max_samples, sample_times, sample_values, &
                   t, step, steps_since_reinit, next_probe_time, budget, t_target, &
                   n_steps, dt_min, dt_max, dt_sum, timings, n_samples, status, failed_id)
    use, intrinsic :: iso_c_binding, only: c_double, c_int
    use sph_scheme, only: scheme_t, STATUS_INVALID_INPUT, DIFFUSION_OFF, DIFFUSION_ANTUONO, &
                          REINIT_OFF, REINIT_MLS
    use sph_particles, only: particle_state_t, allocate_state, KIND_FLUID, KIND_BODY
    use sph_cell_list, only: cell_list_t, allocate_cell_list
    use sph_kernels, only: kernel_support_factor, kernel_is_valid
    use sph_motion, only: motion_t, motion_is_valid, set_motion
    use sph_probes, only: probe_set_t, probe_kind_is_valid
    use sph_integrator, only: run_clock_t, run_report_t, advance_to
    implicit none
    integer(c_int), intent(in) :: n
    real(c_double), intent(inout) :: x(n), y(n), u(n), v(n), rho(n), p(n), m(n)
    real(c_double), intent(inout) :: x_ref(n), y_ref(n), normal_x(n), normal_y(n)
    integer(c_int), intent(inout) :: kind(n), id(n)
    integer(c_int), intent(in) :: kernel, diffusion, reinit, reinit_every
    real(c_double), intent(in) :: h, c0, rho0, gamma, gravity_x, gravity_y, alpha, delta
    real(c_double), intent(in) :: cfl, force_cfl
    real(c_double), intent(in) :: box_lo_x, box_lo_y, box_hi_x, box_hi_y
    integer(c_int), intent(in) :: periodic_x, periodic_y
    integer(c_int), intent(in) :: motion_law, ramp_shape, n_table
    real(c_double), intent(in) :: motion_params(12), table_t(n_table), table_q(3 * n_table)
    ! n_probes of the n_probe_slots (>= 1, so that no array is empty) are in use
    integer(c_int), intent(in) :: n_probes, n_probe_slots, max_samples
    integer(c_int), intent(in) :: probe_kind(n_probe_slots)
    real(c_double), intent(in) :: probe_x(n_probe_slots), probe_y(n_probe_slots)
    real(c_double), intent(in) :: probe_param(n_probe_slots)
    real(c_double), intent(in) :: probe_interval
    real(c_double), intent(inout) :: sample_times(max_samples)
    real(c_double), intent(inout) :: sample_values(n_probe_slots * max_samples)
    real(c_double), intent(inout) :: t, next_probe_time
    ! work of the body, viscous and diffusive dissipation and wall work since t = 0
    ! (run_clock_t)
    real(c_double), intent(inout) :: budget(4)
    integer(c_int), intent(inout) :: step, steps_since_reinit
    real(c_double), intent(in) :: t_target
    integer(c_int), intent(out) :: n_steps, n_samples, status, failed_id
    real(c_double), intent(out) :: dt_min, dt_max, dt_sum
    ! wall time in the loop: binning, whole sort, placing bodies, probes and budget
    real(c_double), intent(out) :: timings(4)
    !f2py integer, intent(hide), depend(x) :: n = len(x)
    !f2py integer, intent(hide), depend(table_t) :: n_table = len(table_t)
    !f2py integer, intent(hide), depend(probe_kind) :: n_probe_slots = len(probe_kind)
    !f2py integer, intent(hide), depend(sample_times) :: max_samples = len(sample_times)
    !f2py threadsafe

    type(particle_state_t) :: state
    type(cell_list_t) :: cells
    type(scheme_t) :: scheme
    type(motion_t) :: motion
    type(probe_set_t) :: probes
    type(run_clock_t) :: clock
    type(run_report_t) :: report
    integer :: cell_status

    n_steps = 0
    n_samples = 0
    failed_id = -1
    dt_min = 0.0_c_double
    dt_max = 0.0_c_double
    dt_sum = 0.0_c_double
    timings = 0.0_c_double
    status = STATUS_INVALID_INPUT
    if (.not. kernel_is_valid(kernel) .or. h <= 0 .or. c0 <= 0 .or. n < 1) return
    if (cfl <= 0 .or. force_cfl <= 0 .or. reinit_every < 1) return
    if (diffusion < DIFFUSION_OFF .or. diffusion > DIFFUSION_ANTUONO) return
    if (reinit < REINIT_OFF .or. reinit > REINIT_MLS) return
    if (rho0 <= 0 .or. gamma <= 1 .or. alpha < 0 .or. delta < 0) return
    if (any(kind < KIND_FLUID .or. kind > KIND_BODY)) return
    if (n_probes > n_probe_slots .or. n_probes < 0) return
    ! an interval below the spacing of the times it is added to would never advance the
    ! next sample time (also refuses NaN)
    if (n_probes > 0 .and. .not. (probe_interval > 4 * spacing(max(abs(t_target), &
                                                                    abs(t), 1.0_c_double)))) &
        return
    if (n_probes > 0) then
        if (.not. all(probe_kind_is_valid(probe_kind(1:n_probes)))) return
    end if

    scheme%kernel = kernel
    scheme%h = h
    scheme%c0 = c0
    scheme%rho0 = rho0
    scheme%gamma = gamma
    scheme%gravity = [gravity_x, gravity_y]
    scheme%alpha = alpha
    scheme%diffusion = diffusion
    scheme%delta = delta
    scheme%reinit = reinit
    scheme%reinit_every = reinit_every
    scheme%cfl = cfl
    scheme%force_cfl = force_cfl

    call set_motion(motion, motion_law, motion_params, ramp_shape, table_t, &
                    reshape(table_q, [3, n_table]))
    if (.not. motion_is_valid(motion)) return

    probes%n = n_probes
    probes%kind = probe_kind(1:n_probes)
    probes%x = probe_x(1:n_probes)
    probes%y = probe_y(1:n_probes)
    probes%param = probe_param(1:n_probes)
    probes%interval = probe_interval
    probes%capacity = max_samples
    allocate (probes%times(max_samples), probes%values(n_probes, max_samples))

    call allocate_state(state, n)
    state%x = x
    state%y = y
    state%u = u
    state%v = v
    state%rho = rho
    state%p = p
    state%m = m
    state%x_ref = x_ref
    state%y_ref = y_ref
    ! normals are given in the body frame; bodies are rotated by move_bodies
    state%normal_ref_x = normal_x
    state%normal_ref_y = normal_y
    state%normal_x = normal_x
    state%normal_y = normal_y
    state%kind = kind
    state%id = id

    call allocate_cell_list(cells, n, kernel_support_factor(kernel) * h, &
                            [box_lo_x, box_lo_y], [box_hi_x, box_hi_y], &
                            [periodic_x /= 0, periodic_y /= 0], cell_status)
    if (cell_status /= 0) return

    clock%t = t
    clock%step = step
    clock%steps_since_reinit = steps_since_reinit
    clock%next_probe_time = next_probe_time
    clock%budget = budget
    call advance_to(state, cells, scheme, motion, probes, clock, t_target, report)

    x = state%x
    y = state%y
    u = state%u
    v = state%v
    rho = state%rho
    p = state%p
    m = state%m
    x_ref = state%x_ref
    y_ref = state%y_ref
    normal_x = state%normal_ref_x
    normal_y = state%normal_ref_y
    kind = state%kind
    id = state%id
    t = clock%t
    step = clock%step
    steps_since_reinit = clock%steps_since_reinit
    next_probe_time = clock%next_probe_time
    budget = clock%budget
    n_samples = probes%n_samples
    sample_times(1:n_samples) = probes%times(1:n_samples)
    sample_values(1:n_probes * n_samples) = reshape(probes%values(:, 1:n_samples), &
                                                    [n_probes * n_samples])
    n_steps = report%n_steps
    dt_min = report%dt_min
    dt_max = report%dt_max
    dt_sum = report%dt_sum
    timings = [report%binning_seconds, report%sort_seconds, report%motion_seconds, &
               report%probe_seconds]
    status = report%status
    failed_id = report%failed_id
end subroutine advance

! The prescribed motion at the given times: (X, Y, theta) and their first two time
! derivatives, as the step loop evaluates them (tests of the Python mirror).
subroutine motion_samples(n, motion_law, motion_params, ramp_shape, n_table, table_t, &
                          table_q, times, q, dq, ddq, status)
    use, intrinsic :: iso_c_binding, only: c_double, c_int
    use sph_motion, only: motion_t, motion_is_valid, set_motion, prepare_motion, &
                          evaluate_motion
    implicit none
    integer(c_int), intent(in) :: n, motion_law, ramp_shape, n_table
    real(c_double), intent(in) :: motion_params(12), table_t(n_table), table_q(3 * n_table)
    real(c_double), intent(in) :: times(n)
    real(c_double), intent(out) :: q(3 * n), dq(3 * n), ddq(3 * n)
    integer(c_int), intent(out) :: status
    !f2py integer, intent(hide), depend(times) :: n = len(times)
    !f2py integer, intent(hide), depend(table_t) :: n_table = len(table_t)
    type(motion_t) :: motion
    integer :: k

    q = 0
    dq = 0
    ddq = 0
    status = 1
    call set_motion(motion, motion_law, motion_params, ramp_shape, table_t, &
                    reshape(table_q, [3, n_table]))
    if (.not. motion_is_valid(motion)) return
    call prepare_motion(motion)
    do k = 1, n
        call evaluate_motion(motion, times(k), q(3 * k - 2:3 * k), dq(3 * k - 2:3 * k), &
                             ddq(3 * k - 2:3 * k))
    end do
    status = 0
end subroutine motion_samples

subroutine max_threads(n_threads)
    use, intrinsic :: iso_c_binding, only: c_int
    !$ use omp_lib, only: omp_get_max_threads
    implicit none
    integer(c_int), intent(out) :: n_threads
    n_threads = 1
    !$ n_threads = omp_get_max_threads()
end subroutine max_threads

! While armed, SIGINT and SIGTERM only ask the step loop to stop between two steps
! (status 5, the signal's number as failed_id); disarming restores the handlers
! that were there (Python's).
subroutine arm_stop_signals()
    use sph_stop_signal, only: start_noting_signals
    implicit none
    call start_noting_signals()
end subroutine arm_stop_signals

subroutine disarm_stop_signals()
    use sph_stop_signal, only: stop_noting_signals
    implicit none
    call stop_noting_signals()
end subroutine disarm_stop_signals

subroutine set_threads(n_threads)
    use, intrinsic :: iso_c_binding, only: c_int
    !$ use omp_lib, only: omp_set_num_threads
    implicit none
    integer(c_int), intent(in) :: n_threads
    !$ call omp_set_num_threads(n_threads)
end subroutine set_threads

subroutine kernel_samples(n, kernel, h, r, w, f)
    use, intrinsic :: iso_c_binding, only: c_double, c_int
    use sph_kernels, only: kernel_value, kernel_gradient_factor
    implicit none
    integer(c_int), intent(in) :: n, kernel
    real(c_double), intent(in) :: h, r(n)
    real(c_double), intent(out) :: w(n), f(n)
    !f2py integer, intent(hide), depend(r) :: n = len(r)
    integer :: k
    do k = 1, n
        w(k) = kernel_value(kernel, r(k), h)
        f(k) = kernel_gradient_factor(kernel, r(k), h)
    end do
end subroutine kernel_samples

subroutine eos_pressure(n, rho, rho0, c0, gamma, p)
    use, intrinsic :: iso_c_binding, only: c_double, c_int
    use sph_eos, only: tait_pressure
    implicit none
    integer(c_int), intent(in) :: n
    real(c_double), intent(in) :: rho(n), rho0, c0, gamma
    real(c_double), intent(out) :: p(n)
    !f2py integer, intent(hide), depend(rho) :: n = len(rho)
    p = tait_pressure(rho, rho0, c0, gamma)
end subroutine eos_pressure

subroutine eos_density(n, p, rho0, c0, gamma, rho)
    use, intrinsic :: iso_c_binding, only: c_double, c_int
    use sph_eos, only: tait_density
    implicit none
    integer(c_int), intent(in) :: n
    real(c_double), intent(in) :: p(n), rho0, c0, gamma
    real(c_double), intent(out) :: rho(n)
    !f2py integer, intent(hide), depend(p) :: n = len(p)
    rho = tait_density(p, rho0, c0, gamma)
end subroutine eos_density

! Neighbours within `radius` of every particle, through the cell list: their count
! and the sum of their indices (1-based, input order), for checks against brute force.
subroutine neighbour_census(n, x, y, radius, box_lo_x, box_lo_y, box_hi_x, box_hi_y, &
                            periodic_x, periodic_y, counts, index_sums, status)
    use, intrinsic :: iso_c_binding, only: c_double, c_int
    use sph_diagnostics, only: count_neighbours
    implicit none
    integer(c_int), intent(in) :: n, periodic_x, periodic_y
    real(c_double), intent(in) :: x(n), y(n), radius
    real(c_double), intent(in) :: box_lo_x, box_lo_y, box_hi_x, box_hi_y
    integer(c_int), intent(out) :: counts(n), status
    real(c_double), intent(out) :: index_sums(n)
    !f2py integer, intent(hide), depend(x) :: n = len(x)
    call count_neighbours(x, y, radius, [box_lo_x, box_lo_y], [box_hi_x, box_hi_y], &
                          [periodic_x /= 0, periodic_y /= 0], counts, index_sums, status)
end subroutine neighbour_census

! Per particle: sum_j V_j grad_i W_ij and the matrix sum_j V_j grad_i W_ij (x) (x_j - x_i),
! in input order (all particles as neighbours).
subroutine kernel_moments(n, kernel, h, x, y, volume, box_lo_x, box_lo_y, box_hi_x, &
                          box_hi_y, periodic_x, periodic_y, gradient_x, gradient_y, &
                          m11, m12, m21, m22, status)
    use, intrinsic :: iso_c_binding, only: c_double, c_int
    use sph_diagnostics, only: gradient_moments
    implicit none
    integer(c_int), intent(in) :: n, kernel, periodic_x, periodic_y
    real(c_double), intent(in) :: h, x(n), y(n), volume(n)
    real(c_double), intent(in) :: box_lo_x, box_lo_y, box_hi_x, box_hi_y
    real(c_double), intent(out) :: gradient_x(n), gradient_y(n), m11(n), m12(n), m21(n), m22(n)
    integer(c_int), intent(out) :: status
    !f2py integer, intent(hide), depend(x) :: n = len(x)
    call gradient_moments(kernel, h, x, y, volume, [box_lo_x, box_lo_y], [box_hi_x, box_hi_y], &
                          [periodic_x /= 0, periodic_y /= 0], gradient_x, gradient_y, &
                          m11, m12, m21, m22, status)
end subroutine kernel_moments

! Time the core's passes on a particle set (benchmarks): seconds per cell sort, per
! rate evaluation and per floor loop (distance and kernel gradient only), with cells
! of 1 / subdivision of the search radius (the solver uses the default subdivision).
subroutine time_passes(n, x, y, u, v, rho, m, kind, kernel, h, c0, rho0, gamma, gravity_y, &
                       alpha, diffusion, delta, cfl, box_lo_x, box_lo_y, box_hi_x, box_hi_y, &
                       subdivision, n_repeat, bin_seconds, sort_seconds, rates_seconds, &
                       floor_seconds, status)
    use, intrinsic :: iso_c_binding, only: c_double, c_int
    use sph_scheme, only: scheme_t, STATUS_INVALID_INPUT
    use sph_particles, only: particle_state_t, allocate_state
    use sph_cell_list, only: cell_list_t, allocate_cell_list
    use sph_kernels, only: kernel_support_factor, kernel_is_valid
    use sph_timing, only: time_pass_set => time_passes
    implicit none
    integer(c_int), intent(in) :: n, kernel, diffusion, subdivision, n_repeat
    real(c_double), intent(in) :: x(n), y(n), u(n), v(n), rho(n), m(n)
    integer(c_int), intent(in) :: kind(n)
    real(c_double), intent(in) :: h, c0, rho0, gamma, gravity_y, alpha, delta, cfl
    real(c_double), intent(in) :: box_lo_x, box_lo_y, box_hi_x, box_hi_y
    real(c_double), intent(out) :: bin_seconds, sort_seconds, rates_seconds, floor_seconds
    integer(c_int), intent(out) :: status
    !f2py integer, intent(hide), depend(x) :: n = len(x)
    !f2py threadsafe
    type(particle_state_t) :: state
    type(cell_list_t) :: cells
    type(scheme_t) :: scheme
    real(c_double) :: checksum
    integer :: k

    status = STATUS_INVALID_INPUT
    bin_seconds = 0
    sort_seconds = 0
    rates_seconds = 0
    floor_seconds = 0
    if (.not. kernel_is_valid(kernel) .or. n_repeat < 1 .or. h <= 0 .or. c0 <= 0) return
    scheme%kernel = kernel
    scheme%h = h
    scheme%c0 = c0
    scheme%rho0 = rho0
    scheme%gamma = gamma
    scheme%gravity = [0.0_c_double, gravity_y]
    scheme%alpha = alpha
    scheme%diffusion = diffusion
    scheme%delta = delta
    scheme%cfl = cfl
    call allocate_state(state, n)
    state%x = x
    state%y = y
    state%u = u
    state%v = v
    state%rho = rho
    state%p = 0
    state%m = m
    state%x_ref = x
    state%y_ref = y
    state%normal_ref_x = 0
    state%normal_ref_y = 0
    state%normal_x = 0
    state%normal_y = 0
    state%kind = kind
    state%id = [(k, k = 0, n - 1)]
    call allocate_cell_list(cells, n, kernel_support_factor(kernel) * h, &
                            [box_lo_x, box_lo_y], [box_hi_x, box_hi_y], [.false., .false.], status, &
                            subdivision)
    if (status /= 0) return
    call time_pass_set(state, cells, scheme, n_repeat, bin_seconds, sort_seconds, &
                       rates_seconds, floor_seconds, checksum, status)
end subroutine time_passes
