! Kernel formulas, included after `contains` by every module whose pair loops need
! them inlined. r is the pair distance, h the smoothing length.

    ! Wendland C2: W = 7/(4 pi h^2) (1 - q/2)^4 (2 q + 1), q in [0, 2].
    elemental real(wp) function wendland_c2_value(r, h)
        real(wp), intent(in) :: r, h
        real(wp) :: q, t
        q = r / h
        t = max(1.0_wp - 0.5_wp * q, 0.0_wp)
        wendland_c2_value = 7.0_wp / (4.0_wp * pi * h * h) * t**4 * (2.0_wp * q + 1.0_wp)
    end function wendland_c2_value

    elemental real(wp) function wendland_c2_gradient_factor(r, h)
        real(wp), intent(in) :: r, h
        real(wp) :: t
        t = max(1.0_wp - 0.5_wp * r / h, 0.0_wp)
        wendland_c2_gradient_factor = -35.0_wp / (4.0_wp * pi * h**4) * t**3
    end function wendland_c2_gradient_factor

    ! Cubic B-spline (Monaghan & Lattanzio 1985), sigma = 10 / (7 pi h^2).
    elemental real(wp) function cubic_spline_value(r, h)
        real(wp), intent(in) :: r, h
        real(wp) :: q, a, b
        q = r / h
        a = max(2.0_wp - q, 0.0_wp)
        b = max(1.0_wp - q, 0.0_wp)
        cubic_spline_value = 10.0_wp / (7.0_wp * pi * h * h) * 0.25_wp * (a**3 - 4.0_wp * b**3)
    end function cubic_spline_value

    elemental real(wp) function cubic_spline_gradient_factor(r, h)
        real(wp), intent(in) :: r, h
        real(wp) :: q, a, b
        q = r / h
        a = max(2.0_wp - q, 0.0_wp)
        b = max(1.0_wp - q, 0.0_wp)
        ! dW/dq / q, written so that q -> 0 is finite: (-3 a^2 + 12 b^2) / 4q -> -3 + 9q/4
        if (q < 1.0_wp) then
            cubic_spline_gradient_factor = -3.0_wp + 2.25_wp * q
        else
            cubic_spline_gradient_factor = -0.75_wp * a * a / q
        end if
        cubic_spline_gradient_factor = cubic_spline_gradient_factor &
            * 10.0_wp / (7.0_wp * pi * h**4)
    end function cubic_spline_gradient_factor

    ! Quintic spline (Morris 1997), support 3h, sigma = 7 / (478 pi h^2).
    elemental real(wp) function quintic_spline_value(r, h)
        real(wp), intent(in) :: r, h
        real(wp) :: q, a, b, c
        q = r / h
        a = max(3.0_wp - q, 0.0_wp)
        b = max(2.0_wp - q, 0.0_wp)
        c = max(1.0_wp - q, 0.0_wp)
        quintic_spline_value = 7.0_wp / (478.0_wp * pi * h * h) &
            * (a**5 - 6.0_wp * b**5 + 15.0_wp * c**5)
    end function quintic_spline_value

    elemental real(wp) function quintic_spline_gradient_factor(r, h)
        real(wp), intent(in) :: r, h
        real(wp) :: q, a, b, c
        q = r / h
        a = max(3.0_wp - q, 0.0_wp)
        b = max(2.0_wp - q, 0.0_wp)
        c = max(1.0_wp - q, 0.0_wp)
        if (q < 1.0e-12_wp) then
            ! limit of (dW/dq) / q at the origin is d2W/dq2 = 20 (27 - 6*8 + 15) = -120
            quintic_spline_gradient_factor = -120.0_wp
        else
            quintic_spline_gradient_factor = &
                (-5.0_wp * a**4 + 30.0_wp * b**4 - 75.0_wp * c**4) / q
        end if
        quintic_spline_gradient_factor = quintic_spline_gradient_factor &
            * 7.0_wp / (478.0_wp * pi * h**4)
    end function quintic_spline_gradient_factor
