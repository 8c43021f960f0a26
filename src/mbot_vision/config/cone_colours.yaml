# HSV ranges of the cone colours, OpenCV's scale: hue 0-179 (degrees / 2), saturation and value
# 0-255. Each colour lists one or more [[h_low, s_low, v_low], [h_high, s_high, v_high]] ranges
# (red wraps around hue 0, so it has two). The saturation floor keeps grey walls, white tag
# borders and the floor out; the value floor keeps dark shadows out. Hue centres of the cones
# (their sRGB colours): red 0, orange ~14, yellow ~27, green ~65, blue ~113, violet ~140.
red:    [[[0, 110, 60], [7, 255, 255]], [[172, 110, 60], [179, 255, 255]]]
orange: [[[8, 110, 80], [19, 255, 255]]]
yellow: [[[20, 90, 80], [35, 255, 255]]]
green:  [[[40, 90, 40], [88, 255, 255]]]
blue:   [[[100, 110, 40], [127, 255, 255]]]
violet: [[[128, 70, 40], [165, 255, 255]]]
