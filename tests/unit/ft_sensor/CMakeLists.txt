# unit tests of ft_sensor
