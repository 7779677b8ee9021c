# sources of src/classify are added here
