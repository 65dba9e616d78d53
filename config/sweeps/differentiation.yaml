description: Differentiation of the instantaneous kinematics (what the targets are compared against).
parameters:
  differentiation:
    fd2: {method: finite_difference, params: {order: 2}}
    savgol-0.1s: {method: savgol, params: {window_s: 0.1, polyorder: 3}}
    savgol-0.2s: {method: savgol, params: {window_s: 0.2, polyorder: 3}}
    savgol-0.3s: {method: savgol, params: {window_s: 0.3, polyorder: 3}}
    spline: {method: spline, params: {}}
