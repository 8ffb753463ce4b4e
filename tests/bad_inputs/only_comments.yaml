# broken: nothing but comments
# masses and springs will go here
