# sources of src/integrator are added here
