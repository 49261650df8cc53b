# components/ft_sensor: see the sensor-drivers, perception and end-to-end issues.
