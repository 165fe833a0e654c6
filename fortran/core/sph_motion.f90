!> Prescribed rigid motion of body particles (sloshing tanks, wave makers):
!> translation X(t), Y(t) and rotation theta(t) about a pivot, each harmonic with a
!> smooth start ramp, or interpolated from a time table. Position, velocity and
!> acceleration are exact derivatives of one law, evaluated at every sub-step.
!>
!> The Adami wall pressure takes the wall acceleration, so a jump in it is a pressure
!> jump at every wall particle: both laws are C2 in time. The default ramp is the
!> quintic smoothstep (displacement, velocity and acceleration continuous at both of
!> its ends); the half-cosine ramp, whose acceleration jumps where it ends, is kept
!> for comparison. Tables are interpolated by a natural cubic spline.
module sph_motion
    use sph_kinds, only: wp
    use sph_codes, only: MOTION_NONE, MOTION_HARMONIC, MOTION_TABLE, RAMP_SMOOTHSTEP, &
        RAMP_HALF_COSINE, MOTION_PARAM_PIVOT, MOTION_PARAM_RAMP_TIME, MOTION_PARAM_AMPLITUDE, &
        MOTION_PARAM_OMEGA, MOTION_PARAM_PHASE, MOTION_PARAM_COUNT, MOTION_DEFORMING_SECTION, &
        MOTION_PARAM_SECTION_LEVELS, MOTION_PARAM_SECTION_LAYERS, MOTION_PARAM_SECTION_SLOTS, &
        MOTION_PARAM_SECTION_SPACING, MOTION_PARAM_SECTION_MASS, MOTION_PARAM_SECTION_DENSITY, &
        STATUS_OK
    use sph_particles, only: particle_state_t
    use sph_section, only: section_t, set_section, section_is_valid, place_section, claim_slots, &
        section_half_breadth
    implicit none
    private

    public :: motion_t, MOTION_NONE, MOTION_HARMONIC, MOTION_TABLE
    public :: RAMP_SMOOTHSTEP, RAMP_HALF_COSINE
    public :: evaluate_motion, move_bodies, motion_is_valid, prepare_motion, set_motion
    public :: claim_body_slots
    public :: body_to_world, world_to_body, body_direction, body_point_at

    real(wp), parameter :: pi = 3.141592653589793238462643383279502884_wp

    type :: motion_t
        integer :: law = MOTION_NONE
        real(wp) :: pivot(2) = 0.0_wp
        real(wp) :: ramp_time = 0.0_wp
        integer :: ramp_shape = RAMP_SMOOTHSTEP
        ! harmonic: amplitude, angular frequency, phase of X, Y, theta
        real(wp) :: amplitude(3) = 0.0_wp, omega(3) = 0.0_wp, phase(3) = 0.0_wp
        ! table: times and X, Y, theta at those times, and the spline's second
        ! derivatives there (prepare_motion)
        real(wp), allocatable :: table_t(:), table_q(:, :), table_curvature(:, :)
        ! deforming section: its table and contour (sph_section)
        type(section_t) :: section
    end type motion_t

contains

    !> A law from flat parameters: params = pivot (2), ramp time, then amplitude, angular
    !> frequency and phase of X, Y, theta (3 each); table_q = X, Y, theta at table_t(1),
    !> then at table_t(2), ... A deforming section reads params and table_q as
    !> set_section does (MOTION_PARAM_SECTION_* in sph_codes).
    subroutine set_motion(motion, law, params, ramp_shape, table_t, table_q)
        type(motion_t), intent(out) :: motion
        integer, intent(in) :: law, ramp_shape
        real(wp), intent(in) :: params(MOTION_PARAM_COUNT), table_t(:), table_q(:)
        motion%law = law
        if (law == MOTION_DEFORMING_SECTION) then
            call set_section(motion%section, nint(params(MOTION_PARAM_SECTION_LEVELS)), &
                             nint(params(MOTION_PARAM_SECTION_LAYERS)), &
                             nint(params(MOTION_PARAM_SECTION_SLOTS)), &
                             params(MOTION_PARAM_SECTION_SPACING), &
                             params(MOTION_PARAM_SECTION_MASS), &
                             params(MOTION_PARAM_SECTION_DENSITY), table_t, table_q)
            return
        end if
        motion%pivot = params(MOTION_PARAM_PIVOT:MOTION_PARAM_PIVOT + 1)
        motion%ramp_time = params(MOTION_PARAM_RAMP_TIME)
        motion%ramp_shape = ramp_shape
        motion%amplitude = params(MOTION_PARAM_AMPLITUDE:MOTION_PARAM_AMPLITUDE + 2)
        motion%omega = params(MOTION_PARAM_OMEGA:MOTION_PARAM_OMEGA + 2)
        motion%phase = params(MOTION_PARAM_PHASE:MOTION_PARAM_PHASE + 2)
        motion%table_t = table_t
        if (size(table_q) == 3 * size(table_t)) then
            motion%table_q = reshape(table_q, [3, size(table_t)])
        else
            allocate (motion%table_q(0, 0))     ! motion_is_valid refuses a table law so
        end if
    end subroutine set_motion

    pure logical function motion_is_valid(motion)
        type(motion_t), intent(in) :: motion
        integer :: n
        motion_is_valid = motion%ramp_time >= 0.0_wp .and. &
            (motion%ramp_shape == RAMP_SMOOTHSTEP .or. motion%ramp_shape == RAMP_HALF_COSINE)
        select case (motion%law)
        case (MOTION_NONE, MOTION_HARMONIC)
        case (MOTION_TABLE)
            if (.not. allocated(motion%table_t) .or. .not. allocated(motion%table_q)) then
                motion_is_valid = .false.
            else
                n = size(motion%table_t)
                if (n < 2 .or. size(motion%table_q, 1) /= 3 .or. size(motion%table_q, 2) /= n) then
                    motion_is_valid = .false.
                else
                    motion_is_valid = motion_is_valid .and. &
                        all(motion%table_t(2:) > motion%table_t(:n - 1))
                end if
            end if
        case (MOTION_DEFORMING_SECTION)
            motion_is_valid = section_is_valid(motion%section)
        case default
            motion_is_valid = .false.
        end select
    end function motion_is_valid

    !> Before the step loop, with the state's index lists: the slots the particles of
    !> each deforming section hold; valid is false if one is out of range or taken
    !> twice.
    subroutine claim_body_slots(motions, state, valid)
        type(motion_t), intent(inout) :: motions(:)
        type(particle_state_t), intent(in) :: state
        logical, intent(out) :: valid
        integer :: b
        valid = .true.
        do b = 1, size(motions)
            if (motions(b)%law == MOTION_DEFORMING_SECTION) &
                call claim_slots(motions(b)%section, b, state, valid)
            if (.not. valid) return
        end do
    end subroutine claim_body_slots

    !> Once per call, before the step loop: the spline of a table law.
    subroutine prepare_motion(motion)
        type(motion_t), intent(inout) :: motion
        integer :: k
        if (motion%law /= MOTION_TABLE) return
        if (allocated(motion%table_curvature)) deallocate (motion%table_curvature)
        allocate (motion%table_curvature(3, size(motion%table_t)))
        do k = 1, 3
            call natural_spline(motion%table_t, motion%table_q(k, :), &
                                motion%table_curvature(k, :))
        end do
    end subroutine prepare_motion

    !> Second derivatives of the natural cubic spline through (t, q): the tridiagonal
    !> system of C2 continuity, solved by the Thomas algorithm (pysph_f.core.motion mirrors it).
    pure subroutine natural_spline(t, q, curvature)
        real(wp), intent(in) :: t(:), q(:)
        real(wp), intent(out) :: curvature(:)
        real(wp) :: upper(size(t)), rhs(size(t)), pivot_value, left, right
        integer :: n, j
        n = size(t)
        curvature = 0.0_wp
        if (n < 3) return
        ! rows j = 2 .. n-1: left M_{j-1} + 2 (left + right) M_j + right M_{j+1} = rhs_j
        upper = 0.0_wp
        rhs = 0.0_wp
        do j = 2, n - 1
            left = t(j) - t(j - 1)
            right = t(j + 1) - t(j)
            pivot_value = 2.0_wp * (left + right) - left * upper(j - 1)
            upper(j) = right / pivot_value
            rhs(j) = (6.0_wp * ((q(j + 1) - q(j)) / right - (q(j) - q(j - 1)) / left) &
                      - left * rhs(j - 1)) / pivot_value
        end do
        do j = n - 1, 2, -1
            curvature(j) = rhs(j) - upper(j) * curvature(j + 1)
        end do
    end subroutine natural_spline

    !> q = (X, Y, theta) and its first two time derivatives at time t.
    pure subroutine evaluate_motion(motion, t, q, dq, ddq)
        type(motion_t), intent(in) :: motion
        real(wp), intent(in) :: t
        real(wp), intent(out) :: q(3), dq(3), ddq(3)
        real(wp) :: r, dr, ddr, s, c, arg
        integer :: k

        q = 0.0_wp
        dq = 0.0_wp
        ddq = 0.0_wp
        select case (motion%law)
        case (MOTION_HARMONIC)
            call start_ramp(motion%ramp_shape, motion%ramp_time, t, r, dr, ddr)
            do k = 1, 3
                arg = motion%omega(k) * t + motion%phase(k)
                s = motion%amplitude(k) * sin(arg)
                c = motion%amplitude(k) * motion%omega(k) * cos(arg)
                q(k) = r * s
                dq(k) = dr * s + r * c
                ddq(k) = ddr * s + 2.0_wp * dr * c - r * motion%omega(k)**2 * s
            end do
        case (MOTION_TABLE)
            call interpolate_table(motion%table_t, motion%table_q, motion%table_curvature, &
                                   t, q, dq, ddq)
        end select
    end subroutine evaluate_motion

    !> Ramp r(t) from 0 to 1 over ramp_time, with its derivatives.
    pure subroutine start_ramp(shape, ramp_time, t, r, dr, ddr)
        integer, intent(in) :: shape
        real(wp), intent(in) :: ramp_time, t
        real(wp), intent(out) :: r, dr, ddr
        real(wp) :: s, w
        if (ramp_time <= 0.0_wp .or. t >= ramp_time) then
            r = 1.0_wp
            dr = 0.0_wp
            ddr = 0.0_wp
        else if (t <= 0.0_wp) then
            r = 0.0_wp
            dr = 0.0_wp
            ddr = 0.0_wp
        else if (shape == RAMP_HALF_COSINE) then
            w = pi / ramp_time
            r = 0.5_wp * (1.0_wp - cos(w * t))
            dr = 0.5_wp * w * sin(w * t)
            ddr = 0.5_wp * w * w * cos(w * t)
        else
            s = t / ramp_time
            r = s**3 * (10.0_wp - 15.0_wp * s + 6.0_wp * s * s)
            dr = 30.0_wp * s * s * (1.0_wp - s)**2 / ramp_time
            ddr = 60.0_wp * s * (1.0_wp - s) * (1.0_wp - 2.0_wp * s) / ramp_time**2
        end if
    end subroutine start_ramp

    !> Natural cubic spline through the table; held at its end values, at rest,
    !> outside it.
    pure subroutine interpolate_table(times, values, curvature, t, q, dq, ddq)
        real(wp), intent(in) :: times(:), values(:, :), curvature(:, :)
        real(wp), intent(in) :: t
        real(wp), intent(out) :: q(3), dq(3), ddq(3)
        integer :: n, k, lo, hi, mid
        real(wp) :: span, a, b

        n = size(times)
        dq = 0.0_wp
        ddq = 0.0_wp
        if (t <= times(1)) then
            q = values(:, 1)
            return
        else if (t >= times(n)) then
            q = values(:, n)
            return
        end if
        lo = 1
        hi = n
        do while (hi - lo > 1)
            mid = (lo + hi) / 2
            if (times(mid) <= t) then
                lo = mid
            else
                hi = mid
            end if
        end do
        k = lo
        span = times(k + 1) - times(k)
        b = (t - times(k)) / span
        a = 1.0_wp - b
        q = a * values(:, k) + b * values(:, k + 1) &
            + ((a**3 - a) * curvature(:, k) + (b**3 - b) * curvature(:, k + 1)) * span**2 / 6.0_wp
        dq = (values(:, k + 1) - values(:, k)) / span &
             - (3.0_wp * a * a - 1.0_wp) / 6.0_wp * span * curvature(:, k) &
             + (3.0_wp * b * b - 1.0_wp) / 6.0_wp * span * curvature(:, k + 1)
        ddq = a * curvature(:, k) + b * curvature(:, k + 1)
    end subroutine interpolate_table

    !> World position of the body-frame point ref when the body is at q.
    pure function body_to_world(motion, q, ref) result(world)
        type(motion_t), intent(in) :: motion
        real(wp), intent(in) :: q(3), ref(2)
        real(wp) :: world(2), c, s
        c = cos(q(3))
        s = sin(q(3))
        world(1) = motion%pivot(1) + q(1) + c * (ref(1) - motion%pivot(1)) &
                   - s * (ref(2) - motion%pivot(2))
        world(2) = motion%pivot(2) + q(2) + s * (ref(1) - motion%pivot(1)) &
                   + c * (ref(2) - motion%pivot(2))
    end function body_to_world

    !> Body-frame coordinates of the world point when the body is at q.
    pure function world_to_body(motion, q, world) result(ref)
        type(motion_t), intent(in) :: motion
        real(wp), intent(in) :: q(3), world(2)
        real(wp) :: ref(2), c, s, rx, ry
        c = cos(q(3))
        s = sin(q(3))
        rx = world(1) - motion%pivot(1) - q(1)
        ry = world(2) - motion%pivot(2) - q(2)
        ref(1) = motion%pivot(1) + c * rx + s * ry
        ref(2) = motion%pivot(2) - s * rx + c * ry
    end function world_to_body

    !> World direction of the body-frame direction d when the body is at q.
    pure function body_direction(q, d) result(world)
        real(wp), intent(in) :: q(3), d(2)
        real(wp) :: world(2)
        world = [cos(q(3)) * d(1) - sin(q(3)) * d(2), sin(q(3)) * d(1) + cos(q(3)) * d(2)]
    end function body_direction

    !> A point fixed on the body at time t, its world position: for a rigid law the
    !> body-frame point ref; for a deforming section, ref(1) out from the contour at
    !> the height ref(2) (the hull's point at that height, as the plane sees it).
    pure function body_point_at(motion, t, q, ref) result(world)
        type(motion_t), intent(in) :: motion
        real(wp), intent(in) :: t, q(3), ref(2)
        real(wp) :: world(2)
        if (motion%law == MOTION_DEFORMING_SECTION) then
            world = [section_half_breadth(motion%section, t, ref(2)) + ref(1), ref(2)]
        else
            world = body_to_world(motion, q, ref)
        end if
    end function body_point_at

    !> Place every body particle at time t by its body's law: a rigid law puts it at
    !> x = pivot + X + R(theta) (x_ref - pivot), with the rigid-body velocity and
    !> acceleration at that point; a deforming section on its contour, which with
    !> `creating` (at the start of a step, just before the cell sort) also creates
    !> and retires particles, status STATUS_CAPACITY_EXCEEDED if the state is full.
    subroutine move_bodies(state, motions, t, extent_lo, extent_hi, max_speed, creating, status)
        type(particle_state_t), intent(inout) :: state
        type(motion_t), intent(inout) :: motions(:)
        real(wp), intent(in) :: t
        !> bounding box of the moved particles (lo > hi without bodies) and their largest
        !> speed, for the cell sort and the time step
        real(wp), intent(out), optional :: extent_lo(2), extent_hi(2), max_speed
        logical, intent(in), optional :: creating
        integer, intent(out), optional :: status
        real(wp) :: lo(2), hi(2), speed
        integer :: b, body_status
        logical :: may_create

        may_create = .false.
        if (present(creating)) may_create = creating
        lo = huge(1.0_wp)
        hi = -huge(1.0_wp)
        speed = 0.0_wp
        if (present(status)) status = STATUS_OK
        do b = 1, size(motions)
            if (motions(b)%law == MOTION_DEFORMING_SECTION) then
                call place_section(state, motions(b)%section, b, t, may_create, body_status, &
                                   lo, hi, speed)
                if (body_status /= STATUS_OK) then
                    if (present(status)) status = body_status
                    exit
                end if
            else if (state%n_body > 0) then
                call move_rigid_body(state, motions(b), b, t, lo, hi, speed)
            end if
        end do
        if (present(extent_lo)) extent_lo = lo
        if (present(extent_hi)) extent_hi = hi
        if (present(max_speed)) max_speed = speed
    end subroutine move_bodies

    !> The particles of body `body` moved rigidly by its law; the extent and the
    !> largest speed grow to take them in.
    subroutine move_rigid_body(state, motion, body, t, lo, hi, max_speed)
        type(particle_state_t), intent(inout) :: state
        type(motion_t), intent(in) :: motion
        integer, intent(in) :: body
        real(wp), intent(in) :: t
        real(wp), intent(inout) :: lo(2), hi(2), max_speed
        real(wp) :: q(3), dq(3), ddq(3), c, s, rx, ry, ref_x, ref_y
        real(wp) :: lo_x, lo_y, hi_x, hi_y, speed2
        integer :: k, i

        call evaluate_motion(motion, t, q, dq, ddq)
        c = cos(q(3))
        s = sin(q(3))
        lo_x = lo(1)
        lo_y = lo(2)
        hi_x = hi(1)
        hi_y = hi(2)
        speed2 = max_speed**2
        !$omp parallel do default(none) shared(state, motion, body, q, dq, ddq, c, s) &
        !$omp private(k, i, rx, ry, ref_x, ref_y) &
        !$omp reduction(min: lo_x, lo_y) reduction(max: hi_x, hi_y, speed2)
        do k = 1, state%n_body
            i = state%body_index(k)
            if (state%body(i) /= body) cycle
            ref_x = state%x_ref(i) - motion%pivot(1)
            ref_y = state%y_ref(i) - motion%pivot(2)
            rx = c * ref_x - s * ref_y
            ry = s * ref_x + c * ref_y
            state%x(i) = motion%pivot(1) + q(1) + rx
            state%y(i) = motion%pivot(2) + q(2) + ry
            state%u(i) = dq(1) - dq(3) * ry
            state%v(i) = dq(2) + dq(3) * rx
            state%ax(i) = ddq(1) - ddq(3) * ry - dq(3)**2 * rx
            state%ay(i) = ddq(2) + ddq(3) * rx - dq(3)**2 * ry
            state%normal_x(i) = c * state%normal_ref_x(i) - s * state%normal_ref_y(i)
            state%normal_y(i) = s * state%normal_ref_x(i) + c * state%normal_ref_y(i)
            lo_x = min(lo_x, state%x(i))
            lo_y = min(lo_y, state%y(i))
            hi_x = max(hi_x, state%x(i))
            hi_y = max(hi_y, state%y(i))
            speed2 = max(speed2, state%u(i)**2 + state%v(i)**2)
        end do
        !$omp end parallel do
        lo = [lo_x, lo_y]
        hi = [hi_x, hi_y]
        max_speed = sqrt(speed2)
    end subroutine move_rigid_body

end module sph_motion
