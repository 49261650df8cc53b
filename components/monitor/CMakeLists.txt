# components/monitor: see the sensor-drivers, perception and end-to-end issues.
