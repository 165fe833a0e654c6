! Kernel formulas, included after `contains` by every module whose pair loops need
! them inlined (the including module defines `pi`). Each kernel is
!     W(r; h) = sigma / h^2 w(q),   grad_i W = sigma / h^4 f(q) (x_i - x_j),   q = r / h,
! with f = (dw/dq) / q. Hot loops call the dimensionless shapes w(q), f(q) and
! hoist sigma / h^4 out of the pair loop.

    ! Wendland C2: w = (1 - q/2)^4 (2 q + 1), q in [0, 2], sigma = 7 / (4 pi).
    elemental real(wp) function wendland_c2_shape(q)
        real(wp), intent(in) :: q
        real(wp) :: t
        t = max(1.0_wp - 0.5_wp * q, 0.0_wp)
        wendland_c2_shape = t**4 * (2.0_wp * q + 1.0_wp)
    end function wendland_c2_shape

    elemental real(wp) function wendland_c2_gradient_shape(q)
        real(wp), intent(in) :: q
        real(wp) :: t
        t = max(1.0_wp - 0.5_wp * q, 0.0_wp)
        wendland_c2_gradient_shape = -5.0_wp * t**3
    end function wendland_c2_gradient_shape

    ! Cubic B-spline (Monaghan & Lattanzio 1985): w = [(2-q)^3 - 4 (1-q)^3] / 4,
    ! sigma = 10 / (7 pi).
    elemental real(wp) function cubic_spline_shape(q)
        real(wp), intent(in) :: q
        real(wp) :: a, b
        a = max(2.0_wp - q, 0.0_wp)
        b = max(1.0_wp - q, 0.0_wp)
        cubic_spline_shape = 0.25_wp * (a**3 - 4.0_wp * b**3)
    end function cubic_spline_shape

    elemental real(wp) function cubic_spline_gradient_shape(q)
        real(wp), intent(in) :: q
        real(wp) :: a
        ! (dw/dq) / q, written so that q -> 0 stays finite
        if (q < 1.0_wp) then
            cubic_spline_gradient_shape = -3.0_wp + 2.25_wp * q
        else
            a = max(2.0_wp - q, 0.0_wp)
            cubic_spline_gradient_shape = -0.75_wp * a * a / q
        end if
    end function cubic_spline_gradient_shape

    ! Quintic spline (Morris 1997): w = (3-q)^5 - 6 (2-q)^5 + 15 (1-q)^5, support 3h,
    ! sigma = 7 / (478 pi).
    elemental real(wp) function quintic_spline_shape(q)
        real(wp), intent(in) :: q
        real(wp) :: a, b, c
        a = max(3.0_wp - q, 0.0_wp)
        b = max(2.0_wp - q, 0.0_wp)
        c = max(1.0_wp - q, 0.0_wp)
        quintic_spline_shape = a**5 - 6.0_wp * b**5 + 15.0_wp * c**5
    end function quintic_spline_shape

    elemental real(wp) function quintic_spline_gradient_shape(q)
        real(wp), intent(in) :: q
        real(wp) :: a, b, c
        a = max(3.0_wp - q, 0.0_wp)
        b = max(2.0_wp - q, 0.0_wp)
        c = max(1.0_wp - q, 0.0_wp)
        if (q < 1.0e-12_wp) then
            ! limit of (dw/dq) / q at the origin is d2w/dq2 = 20 (27 - 6*8 + 15) = -120
            quintic_spline_gradient_shape = -120.0_wp
        else
            quintic_spline_gradient_shape = (-5.0_wp * a**4 + 30.0_wp * b**4 - 75.0_wp * c**4) / q
        end if
    end function quintic_spline_gradient_shape

    elemental real(wp) function wendland_c2_value(r, h)
        real(wp), intent(in) :: r, h
        wendland_c2_value = 7.0_wp / (4.0_wp * pi * h * h) * wendland_c2_shape(r / h)
    end function wendland_c2_value

    elemental real(wp) function wendland_c2_gradient_factor(r, h)
        real(wp), intent(in) :: r, h
        wendland_c2_gradient_factor = 7.0_wp / (4.0_wp * pi * h**4) * wendland_c2_gradient_shape(r / h)
    end function wendland_c2_gradient_factor

    elemental real(wp) function cubic_spline_value(r, h)
        real(wp), intent(in) :: r, h
        cubic_spline_value = 10.0_wp / (7.0_wp * pi * h * h) * cubic_spline_shape(r / h)
    end function cubic_spline_value

    elemental real(wp) function cubic_spline_gradient_factor(r, h)
        real(wp), intent(in) :: r, h
        cubic_spline_gradient_factor = 10.0_wp / (7.0_wp * pi * h**4) * cubic_spline_gradient_shape(r / h)
    end function cubic_spline_gradient_factor

    elemental real(wp) function quintic_spline_value(r, h)
        real(wp), intent(in) :: r, h
        quintic_spline_value = 7.0_wp / (478.0_wp * pi * h * h) * quintic_spline_shape(r / h)
    end function quintic_spline_value

    elemental real(wp) function quintic_spline_gradient_factor(r, h)
        real(wp), intent(in) :: r, h
        quintic_spline_gradient_factor = 7.0_wp / (478.0_wp * pi * h**4) &
            * quintic_spline_gradient_shape(r / h)
    end function quintic_spline_gradient_factor
